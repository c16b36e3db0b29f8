#include "whatif/tuner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "whatif/fleet_simulation.hpp"

namespace roomwise::whatif {
namespace {

struct Tunable {
    const char* name;
    double lo, hi;
    double* (*field)(FleetOptions&);
};

const std::vector<Tunable>& tunables() {
    static const std::vector<Tunable> t = {
        {"min-attempt-p", 0.0, 1.0,
         [](FleetOptions& o) { return &o.server.expected_min_attempt_p; }},
        {"idle-min-attempt-p", 0.0, 1.0,
         [](FleetOptions& o) { return &o.server.expected_idle_min_attempt_p; }},
        {"observation-hold-s", 0.0, 86400.0,
         [](FleetOptions& o) { return &o.server.expected_observation_hold_s; }},
        {"charging-battery-pct", 0.0, 99.0,
         [](FleetOptions& o) { return &o.weights.thresholds.charging_battery_pct; }},
        {"reserve-battery-pct", 0.0, 100.0,
         [](FleetOptions& o) { return &o.weights.thresholds.reserve_battery_pct; }},
        {"execute.possibility", 0.0, 1e6,
         [](FleetOptions& o) { return &o.weights.execute.possibility; }},
        {"execute.waiting", 0.0, 1e6, [](FleetOptions& o) { return &o.weights.execute.waiting; }},
        {"execute.priority", 0.0, 1e6,
         [](FleetOptions& o) { return &o.weights.execute.priority; }},
        {"execute.battery", 0.0, 1e6, [](FleetOptions& o) { return &o.weights.execute.battery; }},
    };
    return t;
}

const Tunable* find_tunable(const std::string& name) {
    for (const auto& t : tunables()) {
        if (name == t.name) return &t;
    }
    return nullptr;
}

std::string known_names() {
    std::string out;
    for (const auto& t : tunables()) absl::StrAppend(&out, out.empty() ? "" : ", ", t.name);
    return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string part; std::getline(in, part, sep);) out.push_back(part);
    return out;
}

}  // namespace

const std::vector<std::string>& tunable_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& t : tunables()) n.emplace_back(t.name);
        return n;
    }();
    return names;
}

absl::StatusOr<std::vector<TuneParameter>> parse_tune_spec(const std::string& spec) {
    std::vector<TuneParameter> out;
    std::set<std::string> seen;
    for (const auto& part : split(spec, ';')) {
        if (part.empty()) continue;
        const auto eq = part.find('=');
        if (eq == std::string::npos) {
            return absl::InvalidArgumentError(
                absl::StrCat("--tune: '", part, "' is not name=v1,v2,..."));
        }
        TuneParameter p{part.substr(0, eq), {}};
        const Tunable* t = find_tunable(p.name);
        if (t == nullptr) {
            return absl::InvalidArgumentError(absl::StrCat(
                "--tune: unknown setting '", p.name, "' (known: ", known_names(), ")"));
        }
        if (!seen.insert(p.name).second) {
            return absl::InvalidArgumentError(absl::StrCat("--tune: '", p.name, "' given twice"));
        }
        for (const auto& v : split(part.substr(eq + 1), ',')) {
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            if (v.empty() || end == nullptr || *end != '\0' || !std::isfinite(x) || x < t->lo ||
                x > t->hi) {
                return absl::InvalidArgumentError(absl::StrCat(
                    "--tune: ", p.name, " value '", v, "' is not a number in ", t->lo, "..",
                    t->hi));
            }
            if (std::find(p.values.begin(), p.values.end(), x) == p.values.end()) {
                p.values.push_back(x);
            }
        }
        if (p.values.empty()) {
            return absl::InvalidArgumentError(absl::StrCat("--tune: ", p.name, " has no values"));
        }
        out.push_back(std::move(p));
    }
    if (out.empty()) {
        return absl::InvalidArgumentError(
            absl::StrCat("--tune needs at least one name=v1,v2,... (known: ", known_names(), ")"));
    }
    return out;
}

double tune_value(const FleetOptions& options, const std::string& name) {
    FleetOptions copy = options;
    return *find_tunable(name)->field(copy);
}

void set_tune_value(FleetOptions& options, const std::string& name, double value) {
    *find_tunable(name)->field(options) = value;
}

CoordinateSearch::CoordinateSearch(std::vector<TuneParameter> parameters, Point start,
                                   int max_rounds)
    : parameters_(std::move(parameters)), start_(std::move(start)), max_rounds_(max_rounds),
      best_(start_) {
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        auto& v = parameters_[i].values;
        if (std::find(v.begin(), v.end(), start_[i]) == v.end()) v.push_back(start_[i]);
        std::sort(v.begin(), v.end());
    }
}

std::optional<double> CoordinateSearch::score_of(const Point& p) const {
    const auto it = scores_.find(p);
    if (it == scores_.end()) return std::nullopt;
    return it->second;
}

std::vector<CoordinateSearch::Point> CoordinateSearch::next_batch() {
    if (done_) return {};
    if (!started_) {
        started_ = true;
        pending_ = {start_};
        return pending_;
    }
    // Walk the lines until one has points not evaluated yet (or the search ends).
    while (!done_) {
        pending_.clear();
        for (double v : parameters_[parameter_].values) {
            Point p = best_;
            p[parameter_] = v;
            if (!score_of(p)) pending_.push_back(std::move(p));
        }
        if (!pending_.empty()) {
            in_line_ = true;
            return pending_;
        }
        finish_line();
    }
    return {};
}

void CoordinateSearch::report(const Point& point, double score) {
    if (scores_.emplace(point, score).second) evaluated_.emplace_back(point, score);
    pending_.erase(std::remove(pending_.begin(), pending_.end(), point), pending_.end());
    if (pending_.empty() && in_line_) {
        in_line_ = false;
        finish_line();
    }
}

void CoordinateSearch::finish_line() {
    // The best of the line through best_ along the current parameter (ties: the earlier best).
    Point line_best = best_;
    double line_score = score_of(best_).value_or(std::numeric_limits<double>::infinity());
    for (double v : parameters_[parameter_].values) {
        Point p = best_;
        p[parameter_] = v;
        const auto s = score_of(p);
        if (s && *s < line_score) {
            line_score = *s;
            line_best = p;
        }
    }
    if (line_best != best_) {
        best_ = line_best;
        moved_in_round_ = true;
    }
    if (++parameter_ == parameters_.size()) {
        parameter_ = 0;
        ++round_;
        if (!moved_in_round_ || round_ >= max_rounds_) done_ = true;
        moved_in_round_ = false;
    }
}

bool tune_feasible(const TuneOutcome& o, const TuneOutcome& baseline,
                   const TuneObjective& objective) {
    return o.completed >= (1.0 - objective.max_completed_loss) * baseline.completed;
}

double tune_minutes(const TuneOutcome& o, const TuneObjective& objective) {
    const double s =
        o.completion_mean_min + objective.failed_trip_min * o.failed_trips_per_completed;
    return std::isfinite(s) ? s : 1e9;  // nothing completed
}

double tune_score(const TuneOutcome& o, const TuneOutcome& baseline,
                  const TuneObjective& objective) {
    // Infeasible candidates rank after every feasible one, among themselves by the same score.
    const double s = tune_minutes(o, objective);
    return tune_feasible(o, baseline, objective) ? s : 1e9 + s;
}

}  // namespace roomwise::whatif
