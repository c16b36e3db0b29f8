#include "predict_eval/evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "prediction/predictor_factory.hpp"

namespace roomwise::tools {
namespace {

struct Event {
    domain::Timestamp at;
    domain::DoorId door;
    bool open;
};

bool working_time(domain::Timestamp t) {
    const auto wt = domain::week_time_of(t);
    const auto h = wt.time_of_day.count() / 3600;
    return wt.iso_weekday <= 5 && h >= 8 && h < 18;
}

std::vector<Event> sampled(const std::vector<DoorTrace>& doors, domain::Timestamp begin,
                           domain::Timestamp end, const SamplingConfig& sampling) {
    std::vector<Event> out;
    for (const auto& d : doors) {
        for (const auto& r :
             sample_trace(d, begin, end, sampling, static_cast<std::uint64_t>(d.door))) {
            out.push_back({r.at, d.door, r.open});
        }
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Event& a, const Event& b) { return a.at < b.at; });
    return out;
}

}  // namespace

absl::StatusOr<EvalResult> evaluate(const std::vector<DoorTrace>& doors, const EvalOptions& o,
                                    const TruthProfile* truth) {
    using namespace std::chrono;
    if (o.train_days < 1 || o.test_days < 1) {
        return absl::InvalidArgumentError(absl::StrCat(
            "need train days >= 1 and test days >= 1, got ", o.train_days, " and ", o.test_days));
    }
    domain::Timestamp first = domain::Timestamp::max();
    for (const auto& d : doors) {
        if (!d.rows.empty()) first = std::min(first, d.rows.front().at);
    }
    if (first == domain::Timestamp::max()) return absl::InvalidArgumentError("no rows");
    const domain::Timestamp day0 = floor<days>(first);
    const auto train_end = day0 + days(o.train_days);
    const auto test_end = train_end + days(o.test_days);

    const auto train = sampled(doors, day0, train_end, o.sampling);
    const auto test_samples =
        o.test_observe ? sampled(doors, train_end, test_end, o.sampling) : std::vector<Event>{};
    std::vector<Event> rows;
    for (const auto& d : doors) {
        for (const auto& r : d.rows) {
            if (r.at >= train_end && r.at < test_end) rows.push_back({r.at, d.door, r.open});
        }
    }
    std::stable_sort(rows.begin(), rows.end(),
                     [](const Event& a, const Event& b) { return a.at < b.at; });
    if (rows.empty()) {
        return absl::InvalidArgumentError(
            absl::StrCat("no recorded states in the test days ", o.train_days, "..",
                         o.train_days + o.test_days - 1, " (is the trace long enough?)"));
    }

    prediction::PredictorConfig config = o.predictor;
    for (const auto& d : doors) {
        if (!d.group.empty()) config.pooled.door_group[d.door] = d.group;
    }

    EvalResult result;
    result.train_measurements = static_cast<long>(train.size());
    result.test_measurements = static_cast<long>(test_samples.size());
    result.test_rows = static_cast<long>(rows.size());
    result.test_rows_working = static_cast<long>(
        std::count_if(rows.begin(), rows.end(), [](const Event& e) { return working_time(e.at); }));

    // The truth slots to compare against: each working-day hour's next occurrence.
    struct Slot {
        domain::DoorId door;
        domain::Timestamp at;
        double truth;
    };
    std::vector<Slot> slots;
    if (truth != nullptr) {
        for (const auto& d : truth->doors) {
            for (int day = 0; day < 7; ++day) {
                const auto date = train_end + days(day);
                const int wd =
                    static_cast<int>(weekday{sys_days{floor<days>(date)}}.iso_encoding());
                if (wd > 5) continue;
                for (int h = 8; h < 18; ++h) {
                    slots.push_back(
                        {d.id, date + hours(h) + minutes(30),
                         d.p[static_cast<std::size_t>(wd - 1)][static_cast<std::size_t>(h)]});
                }
            }
        }
        double sum = 0;
        for (const auto& s : slots) sum += std::abs(config.prior_open - s.truth);
        if (!slots.empty()) result.prior_mae_working = sum / static_cast<double>(slots.size());
    }

    for (const auto& name : o.models) {
        auto made = prediction::make_predictor(name, config);
        if (!made.ok()) return made.status();
        auto& model = **made;
        for (const auto& e : train) model.observe(e.door, e.at, e.open);
        ModelResult mr;
        mr.model = name;
        for (const auto& d : doors) {
            const std::string what = model.describe(d.door);
            if (!what.empty()) mr.described.push_back(absl::StrCat("door ", d.door, ": ", what));
        }
        if (!slots.empty()) {
            double sum = 0;
            for (const auto& s : slots) sum += std::abs(model.p_open(s.door, s.at) - s.truth);
            mr.mae_working = sum / static_cast<double>(slots.size());
        }
        std::size_t next = 0;
        for (const auto& r : rows) {
            // Measurements strictly before the row: the model never sees what it predicts.
            while (next < test_samples.size() && test_samples[next].at < r.at) {
                const auto& s = test_samples[next++];
                model.observe(s.door, s.at, s.open);
            }
            const double p = model.p_open(r.door, r.at);
            mr.all.add(p, r.open);
            if (working_time(r.at)) mr.working.add(p, r.open);
        }
        result.models.push_back(std::move(mr));
    }
    return result;
}

}  // namespace roomwise::tools
