// roomwise-predict-eval: scores the door-state models (server/prediction, docs/prediction.md)
// on recorded or simulated door traces and prints Markdown.
//
//   roomwise-predict-eval --trace FILE[,FILE...] [--offset-s S] [--train-days 7] [--test-days 2]
//       [--sample dense|robot] [--every-min 10] [--pass-min 15] [--pass-max 45] [--seed 1]
//       [--test-observe] [--models auto,slot,...] [--calibration]
//       [--assert-model auto --assert-brier-max B --assert-error-max E --assert-beats-constant]
//   roomwise-predict-eval --truth truth.csv [--truth-days 14] [--truth-seed 1] ...
//
// Exit status: 0, 1 when an --assert-* fails, 2 on bad flags or unreadable input.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/flags.hpp"
#include "predict_eval/door_trace.hpp"
#include "predict_eval/evaluation.hpp"
#include "predict_eval/truth_profile.hpp"
#include "prediction/predictor_factory.hpp"

namespace {

using namespace roomwise;

constexpr const char* kUsage = R"(roomwise-predict-eval: score door-state models on door traces.

input (one of):
  --trace FILE[,FILE...]   '<unix seconds> <0|1>' per line (one door per file) or CSV
                           'door_id,timestamp,open' (any number of doors)
  --truth FILE             roomwise-sim --truth-out CSV; traces are drawn from it
  --offset-s S             added to every trace timestamp (FreMEn files count from 0; 345600
                           makes 0 a Monday, 1970-01-05)              [0]
  --truth-days N           days drawn from --truth                   [14]
  --truth-seed N           seed of the drawn traces                  [1]
  --dwell-min-s S, --dwell-max-s S  dwell of a drawn state (the simulator's) [120, 600]
split and sampling:
  --train-days N           days 0..N-1 train (day 0 = UTC day of the first row) [7]
  --test-days N            the N days after are scored               [2]
  --sample dense|robot     dense: every --every-min minutes; robot: weekdays 08-18 UTC, a pass
                           every --pass-min..--pass-max minutes at random [dense]
  --every-min N            [10]
  --pass-min N, --pass-max N  [15, 45]
  --seed N                 robot sampling seed                        [1]
  --test-observe           also sample the test days and give each measurement to the models
                           as it is taken (online); default: a forecast from training alone
models and output:
  --models a,b,...         [auto,slot,pooled,periodic,persistence,constant]
  --calibration            print a calibration table per model (working hours)
  --title TEXT             heading of the report
checks (exit 1 when one fails; scores over working hours, weekdays 08-18 UTC):
  --assert-model NAME      the model the checks are about            [auto]
  --assert-brier-max B     its Brier score must be <= B
  --assert-error-max E     its binary error must be <= E
  --assert-beats-constant  its Brier score must be <= the constant model's, over working hours
                           and over all test rows
)";

struct Flags {
    std::string trace;
    std::string truth;
    long offset_s = 0;
    int truth_days = 14;
    long truth_seed = 1;
    double dwell_min_s = 120;
    double dwell_max_s = 600;
    int train_days = 7;
    int test_days = 2;
    std::string sample = "dense";
    int every_min = 10;
    int pass_min = 15;
    int pass_max = 45;
    long seed = 1;
    bool test_observe = false;
    std::string models = "auto,slot,pooled,periodic,persistence,constant";
    bool calibration = false;
    std::string title;
    std::string assert_model = "auto";
    std::optional<double> assert_brier_max;
    std::optional<double> assert_error_max;
    bool assert_beats_constant = false;
};

absl::Status parse_flags(int argc, char** argv, Flags& f, bool& help) {
    common::FlagParser parser("roomwise-predict-eval", common::FlagParser::Environment::kIgnore);
    parser.add("trace", &f.trace, "door trace file(s), comma-separated");
    parser.add("truth", &f.truth, "ground-truth schedule YAML");
    parser.add("offset-s", &f.offset_s, "added to every trace timestamp");
    parser.add("truth-days", &f.truth_days, "days sampled from --truth");
    parser.add("truth-seed", &f.truth_seed, "seed of the --truth sampling");
    parser.add("dwell-min-s", &f.dwell_min_s, "shortest dwell, s");
    parser.add("dwell-max-s", &f.dwell_max_s, "longest dwell, s");
    parser.add("train-days", &f.train_days, "training days");
    parser.add("test-days", &f.test_days, "test days");
    parser.add("sample", &f.sample, "dense or robot");
    parser.add("every-min", &f.every_min, "dense sampling period, min");
    parser.add("pass-min", &f.pass_min, "robot passes, min");
    parser.add("pass-max", &f.pass_max, "robot passes, max");
    parser.add("seed", &f.seed, "sampling seed");
    parser.add("test-observe", &f.test_observe, "models observe the test rows");
    parser.add("models", &f.models, "models to compare");
    parser.add("calibration", &f.calibration, "print calibration tables");
    parser.add("title", &f.title, "report title");
    parser.add("assert-model", &f.assert_model, "model the assertions apply to");
    parser.add("assert-brier-max", &f.assert_brier_max, "its Brier score must be <= B");
    parser.add("assert-error-max", &f.assert_error_max, "its binary error must be <= E");
    parser.add("assert-beats-constant", &f.assert_beats_constant,
               "its Brier score must be <= the constant model's");
    if (auto s = parser.parse(argc, argv); !s.ok()) return s;
    help = parser.help_requested();
    if (help) return absl::OkStatus();
    if (f.trace.empty() == f.truth.empty()) {
        return absl::InvalidArgumentError("give exactly one of --trace and --truth");
    }
    if (f.sample != "dense" && f.sample != "robot") {
        return absl::InvalidArgumentError(
            absl::StrCat("--sample must be dense or robot, got '", f.sample, "'"));
    }
    if (f.every_min < 1)
        return absl::InvalidArgumentError(
            absl::StrCat("--every-min must be >= 1, got ", f.every_min));
    if (f.pass_min < 1 || f.pass_max < f.pass_min) {
        return absl::InvalidArgumentError(absl::StrCat("need 1 <= --pass-min <= --pass-max, got ",
                                                       f.pass_min, " and ", f.pass_max));
    }
    if (f.truth_days < 1)
        return absl::InvalidArgumentError(
            absl::StrCat("--truth-days must be >= 1, got ", f.truth_days));
    if (!(f.dwell_min_s > 0) || f.dwell_max_s < f.dwell_min_s) {
        return absl::InvalidArgumentError(
            absl::StrCat("need 0 < --dwell-min-s <= --dwell-max-s, got ", f.dwell_min_s, " and ",
                         f.dwell_max_s));
    }
    return absl::OkStatus();
}

absl::StatusOr<std::string> read_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) return absl::NotFoundError(absl::StrCat("cannot read '", path, "'"));
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string fmt(double v) { return absl::StrFormat("%.3f", v); }

void print_scores(const tools::EvalResult& r, bool working) {
    std::cout << "| model | Brier | log loss | binary error | rows |";
    if (working && r.prior_mae_working) std::cout << " MAE vs truth |";
    std::cout << "\n|---|---:|---:|---:|---:|";
    if (working && r.prior_mae_working) std::cout << "---:|";
    std::cout << "\n";
    for (const auto& m : r.models) {
        const auto& s = working ? m.working : m.all;
        std::cout << "| " << m.model << " | " << fmt(s.brier()) << " | " << fmt(s.log_loss())
                  << " | " << fmt(s.binary_error()) << " | " << s.count() << " |";
        if (working && m.mae_working) std::cout << " " << fmt(*m.mae_working) << " |";
        std::cout << "\n";
    }
    if (working && r.prior_mae_working) {
        std::cout << "\nMAE of the prior (every slot "
                  << "at prior_open): " << fmt(*r.prior_mae_working) << "\n";
    }
}

void print_calibration(const tools::ModelResult& m) {
    std::cout << "\n#### calibration of " << m.model << " (working hours)\n\n"
              << "| predicted | rows | mean predicted | observed open |\n|---|---:|---:|---:|\n";
    const auto& bins = m.working.calibration();
    for (std::size_t i = 0; i < bins.size(); ++i) {
        const auto& b = bins[i];
        std::cout << absl::StrFormat("| %.1f-%.1f | %d | ", 0.1 * static_cast<double>(i),
                                     0.1 * static_cast<double>(i + 1), b.count);
        if (b.count == 0) {
            std::cout << "- | - |\n";
        } else {
            std::cout << fmt(b.sum_p / static_cast<double>(b.count)) << " | "
                      << fmt(static_cast<double>(b.opened) / static_cast<double>(b.count))
                      << " |\n";
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    Flags f;
    bool help = false;
    if (auto s = parse_flags(argc, argv, f, help); !s.ok()) {
        std::cerr << "roomwise-predict-eval: " << s.message() << "\n";
        return 2;
    }
    if (help) {
        std::cout << kUsage;
        return 0;
    }

    std::vector<tools::DoorTrace> doors;
    std::optional<tools::TruthProfile> truth;
    if (!f.trace.empty()) {
        int next_door = 1;
        for (const auto& path : absl::StrSplit(f.trace, ',', absl::SkipEmpty())) {
            auto text = read_file(std::string(path));
            if (!text.ok()) {
                std::cerr << "roomwise-predict-eval: " << text.status().message() << "\n";
                return 2;
            }
            auto parsed = tools::parse_trace(*text, std::string(path), next_door, f.offset_s);
            if (!parsed.ok()) {
                std::cerr << "roomwise-predict-eval: " << parsed.status().message() << "\n";
                return 2;
            }
            for (auto& d : *parsed) {
                next_door = std::max(next_door, d.door + 1);
                doors.push_back(std::move(d));
            }
        }
    } else {
        auto text = read_file(f.truth);
        if (!text.ok()) {
            std::cerr << "roomwise-predict-eval: " << text.status().message() << "\n";
            return 2;
        }
        auto parsed = tools::TruthProfile::parse(*text, f.truth);
        if (!parsed.ok()) {
            std::cerr << "roomwise-predict-eval: " << parsed.status().message() << "\n";
            return 2;
        }
        truth = std::move(*parsed);
        // A Monday, so that day 0 of the split is a Monday.
        const domain::Timestamp start =
            std::chrono::sys_days{std::chrono::year{2026} / std::chrono::January / 5};
        doors = truth->simulate(start, f.truth_days, f.dwell_min_s, f.dwell_max_s,
                                static_cast<std::uint64_t>(f.truth_seed));
    }

    tools::EvalOptions o;
    o.train_days = f.train_days;
    o.test_days = f.test_days;
    o.sampling.kind = f.sample == "robot" ? tools::SamplingConfig::Kind::kRobot
                                          : tools::SamplingConfig::Kind::kDense;
    o.sampling.every = std::chrono::minutes(f.every_min);
    o.sampling.pass_min = std::chrono::minutes(f.pass_min);
    o.sampling.pass_max = std::chrono::minutes(f.pass_max);
    o.sampling.seed = static_cast<std::uint64_t>(f.seed);
    o.test_observe = f.test_observe;
    for (const auto& m : absl::StrSplit(f.models, ',', absl::SkipEmpty())) o.models.emplace_back(m);
    const bool need_constant =
        f.assert_beats_constant &&
        std::find(o.models.begin(), o.models.end(), "constant") == o.models.end();
    if (need_constant) o.models.emplace_back("constant");

    auto result = tools::evaluate(doors, o, truth ? &*truth : nullptr);
    if (!result.ok()) {
        std::cerr << "roomwise-predict-eval: " << result.status().message() << "\n";
        return 2;
    }
    const auto& r = *result;
    const std::string sampling =
        f.sample == "dense" ? absl::StrCat("dense, every ", f.every_min, " min")
                            : absl::StrCat("robot-like, weekdays 08-18 UTC, a pass every ",
                                           f.pass_min, "-", f.pass_max, " min, seed ", f.seed);
    std::cout << "## " << (f.title.empty() ? (f.trace.empty() ? f.truth : f.trace) : f.title)
              << "\n\n"
              << doors.size() << " door(s); train days 0-" << f.train_days - 1 << ", test days "
              << f.train_days << "-" << f.train_days + f.test_days - 1 << "; sampling " << sampling
              << "; test days " << (f.test_observe ? "observed online" : "not observed (forecast)")
              << ".\n"
              << r.train_measurements << " training measurements, " << r.test_measurements
              << " test measurements; " << r.test_rows << " test rows scored, "
              << r.test_rows_working << " of them in working hours.\n\n"
              << "### working hours (weekdays 08:00-18:00 UTC)\n\n";
    print_scores(r, true);
    std::cout << "\n### all test rows\n\n";
    print_scores(r, false);
    std::cout << "\n### what the models chose after training\n\n";
    for (const auto& m : r.models) {
        if (m.described.empty()) continue;
        std::cout << "- " << m.model << ": ";
        const std::size_t shown = std::min<std::size_t>(m.described.size(), 4);
        for (std::size_t i = 0; i < shown; ++i) std::cout << (i ? "; " : "") << m.described[i];
        if (m.described.size() > shown) std::cout << "; ... (" << m.described.size() << " doors)";
        std::cout << "\n";
    }
    if (f.calibration) {
        for (const auto& m : r.models) print_calibration(m);
    }

    int failures = 0;
    if (f.assert_brier_max || f.assert_error_max || f.assert_beats_constant) {
        const tools::ModelResult* a = nullptr;
        const tools::ModelResult* c = nullptr;
        for (const auto& m : r.models) {
            if (m.model == f.assert_model) a = &m;
            if (m.model == "constant") c = &m;
        }
        if (a == nullptr) {
            std::cerr << "roomwise-predict-eval: --assert-model " << f.assert_model
                      << " is not among --models\n";
            return 2;
        }
        auto check = [&](bool ok, const std::string& what) {
            std::cout << (ok ? "\nPASS " : "\nFAIL ") << what << "\n";
            if (!ok) ++failures;
        };
        if (f.assert_brier_max) {
            check(a->working.brier() <= *f.assert_brier_max,
                  absl::StrCat(a->model, " Brier ", fmt(a->working.brier()),
                               " <= ", *f.assert_brier_max));
        }
        if (f.assert_error_max) {
            check(a->working.binary_error() <= *f.assert_error_max,
                  absl::StrCat(a->model, " binary error ", fmt(a->working.binary_error()),
                               " <= ", *f.assert_error_max));
        }
        if (f.assert_beats_constant && c != nullptr) {
            check(a->working.brier() <= c->working.brier(),
                  absl::StrCat(a->model, " Brier ", fmt(a->working.brier()), " <= constant's ",
                               fmt(c->working.brier()), " (working hours)"));
            check(a->all.brier() <= c->all.brier(),
                  absl::StrCat(a->model, " Brier ", fmt(a->all.brier()), " <= constant's ",
                               fmt(c->all.brier()), " (all test rows)"));
        }
    }
    return failures == 0 ? 0 : 1;
}
