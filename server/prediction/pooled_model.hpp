#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "prediction/concentration_estimate.hpp"
#include "prediction/forgetting.hpp"
#include "prediction/predictor.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::prediction {

/// A door's time-of-day profile with partial pooling (docs/prediction.md, "pooled"):
///
///     near slots        m_gcs = shrink(prior_open, 1, half the counts of slots s-1 and s+1)
///     group slot        p_gcs = shrink(m_gcs, group_pseudo_count,   group g, class c, slot s)
///     door slot         p_dcs = shrink(p_gcs, door_pseudo_count,    door d, class c, slot s)
///     door weekday slot p_dws = shrink(p_dcs, weekday_pseudo_count, door d, weekday w, slot s)
///
/// where class c is working day or rest day (config.working_days), shrink(prior, k, counts) =
/// (k prior + opened) / (k + total), and every count is forgotten with the half-life relative to
/// the latest measurement of the door (or group). So the weekdays share one profile, a weekday
/// deviates from it only with evidence, a new door starts from its group, and an hour never
/// The two inner pseudo-counts are estimated by empirical Bayes unless switched off
/// (config.estimate_pseudo_counts): doors of a group that differ little are pooled strongly.
/// measured falls back to its neighbouring slots, and to prior_open far from anything measured.
class PooledModel final : public Predictor {
public:
    /// Precondition: validate(config).ok().
    explicit PooledModel(const PredictorConfig& config);

    [[nodiscard]] std::string_view name() const override { return "pooled"; }
    void observe(domain::DoorId door, domain::Timestamp at, bool open) override;
    void reset() override;
    [[nodiscard]] double p_open(domain::DoorId door, domain::Timestamp at) const override;
    [[nodiscard]] double uncertainty(domain::DoorId door, domain::Timestamp at) const override;

    /// Which slot of which UTC day `at` is in (slots since the epoch): two times with the same
    /// key get the same p_open and uncertainty from the same state.
    [[nodiscard]] std::int64_t slot_key(domain::Timestamp at) const;

private:
    struct Sums {
        double opened = 0.0;
        double total = 0.0;
        /// Distinct UTC dates with measurements (forgotten like the counts): the independent
        /// evidence the empirical Bayes step counts, since measurements of one slot on one
        /// day are strongly correlated.
        double dates = 0.0;
        long last_date = -1;
        /// Per-date evidence: the sum over the finished dates of (date's weight x the share of
        /// its measurements that were open), and the current date's weight and counts. A date
        /// counts by its own share, so sixty measurements of one closed spell weigh as one
        /// closed look at that date.
        double finished_date_shares = 0.0;
        double date_weight = 0.0, date_opened = 0.0, date_total = 0.0;
    };
    struct GroupState {
        double latest_s = 0.0;
        /// The sum of its doors' by_dates(by_class) per cell: the group's evidence in door-dates.
        std::vector<UnitCounts> door_dates;  ///< 2 * slots_per_day_
        std::vector<domain::DoorId> doors;
        long observations = 0;
        std::array<std::optional<double>, 2> door_k;  ///< estimated, per class
    };
    struct DoorState {
        double latest_s = 0.0;
        std::vector<Sums> by_class;                      ///< 2 * slots_per_day_
        std::vector<Sums> by_weekday;                    ///< 7 * slots_per_day_
        std::array<std::optional<double>, 2> weekday_k;  ///< estimated, per class
    };
    struct Estimate {
        double p = 0.5;
        double n_eff = 0.0;
    };
    struct Place {
        int cls = 0;
        int weekday_index = 0;  ///< 0 = Monday
        int slot = 0;
    };
    [[nodiscard]] Place place_of(domain::Timestamp at) const;
    [[nodiscard]] const std::string& group_of(domain::DoorId door) const;
    [[nodiscard]] Estimate estimate(domain::DoorId door, domain::Timestamp at) const;
    void rescale(double factor);
    [[nodiscard]] static UnitCounts by_dates(const Sums& s, double scale);
    /// Re-estimates the group's door_k and the door's weekday_k for class `cls`.
    void estimate_pseudo_counts(GroupState& g, DoorState& d, int cls);

    PooledModelConfig config_;
    double prior_;
    int slots_per_day_;
    Forgetting forgetting_;
    std::unordered_map<std::string, GroupState> groups_;
    std::unordered_map<domain::DoorId, DoorState> doors_;
};

}  // namespace roomwise::prediction
