#pragma once

#include <array>
#include <chrono>
#include <string>
#include <unordered_map>

#include "absl/status/status.h"
#include "domain/building.hpp"

namespace roomwise::prediction {

/// The thesis's table (door x ISO weekday x time-of-day slot, Beta prior), see slot_model.hpp.
struct SlotModelConfig {
    std::chrono::minutes slot_length{60};  ///< must divide 24 h
    double pseudo_count = 4.0;             ///< k of the Beta prior, >= 0
};

/// The partially pooled profile, see pooled_model.hpp.
struct PooledModelConfig {
    std::chrono::minutes slot_length{60};  ///< must divide 24 h
    /// ISO weekdays (index 0 = Monday) that share the working-day profile; the others share
    /// the rest-day profile.
    std::array<bool, 7> working_days{true, true, true, true, true, false, false};
    double group_pseudo_count = 2.0;     ///< weight of the group's class mean in a group slot
    double door_pseudo_count = 4.0;      ///< weight of the group slot in the door's profile
    double weekday_pseudo_count = 12.0;  ///< weight of the door's profile in a weekday slot
    /// Empirical Bayes: estimate door_pseudo_count per group and class from how much the
    /// group's doors differ, and weekday_pseudo_count per door and class from how much its
    /// weekdays differ (concentration_estimate.hpp); the values above are used until there is
    /// something to estimate from.
    bool estimate_pseudo_counts = true;
    double min_pseudo_count = 0.5;  ///< bounds of an estimated pseudo-count
    double max_pseudo_count = 200.0;
    /// Forgetting: a measurement this much older than the door's latest counts half. 0 = never.
    std::chrono::hours half_life{14 * 24};
    /// Group (room kind, floor, ...) of a door; doors without an entry form the group "".
    std::unordered_map<domain::DoorId, std::string> door_group;
};

/// The FreMEn-family model, see periodic_model.hpp.
struct PeriodicModelConfig {
    int max_components = 42;  ///< candidate periods 1 week / k, k = 1..max_components (4 h)
    int max_order = 30;       ///< orders 0..max_order compete per door
    int default_order = 2;    ///< used until a door has min_scored scored measurements
    int min_scored = 50;
    /// Half-life of the held-out (predict-then-observe) score that picks the order.
    std::chrono::hours score_half_life{7 * 24};
};

/// Persistence on top of the pooled profile, see persistence_model.hpp.
struct PersistenceModelConfig {
    /// An observation older than this says nothing beyond the profile.
    std::chrono::minutes max_gap{6 * 60};
    /// Dwell constant used until a door has min_pairs scored pairs of measurements.
    std::chrono::minutes default_tau{10};
    int min_pairs = 10;
    /// Measurements a door needs before the periodic profile may replace the pooled one.
    int profile_min_scored = 50;
    std::chrono::hours score_half_life{7 * 24};
};

/// Per-door model selection, see auto_model.hpp.
struct AutoModelConfig {
    std::chrono::hours score_half_life{7 * 24};
    /// Measurements a door needs before its best model replaces the fallback (persistence).
    int min_scored = 24;
};

/// A constant per door (the mean of its measurements), the baseline any model must beat.
struct ConstantModelConfig {
    double pseudo_count = 1.0;  ///< Beta prior weight around prior_open
};

/// Everything the models need; immutable once built. Checked with validate().
struct PredictorConfig {
    double prior_open = 0.5;  ///< p_open of a door no model knows anything about (0..1)
    SlotModelConfig slot;
    PooledModelConfig pooled;
    PeriodicModelConfig periodic;
    PersistenceModelConfig persistence;
    AutoModelConfig automatic;
    ConstantModelConfig constant;
};

/// Checks every field; the error names the field (e.g. `pooled.half_life`) and its value.
[[nodiscard]] absl::Status validate(const PredictorConfig& config);

}  // namespace roomwise::prediction
