#include "prediction/predictor_config.hpp"

#include <cmath>

#include "absl/strings/str_format.h"

namespace roomwise::prediction {
namespace {

absl::Status bad(std::string_view field, std::string_view need, double value) {
    return absl::InvalidArgumentError(
        absl::StrFormat("predictor config %s must be %s, got %g", field, need, value));
}

absl::Status check_slot_length(std::string_view field, std::chrono::minutes m) {
    if (m.count() <= 0 || 1440 % m.count() != 0) {
        return bad(field, "a positive divisor of 1440 min", static_cast<double>(m.count()));
    }
    return absl::OkStatus();
}

absl::Status check_count(std::string_view field, double k) {
    if (!(k >= 0.0) || !std::isfinite(k)) return bad(field, ">= 0", k);
    return absl::OkStatus();
}

absl::Status check_min(std::string_view field, long v, long min) {
    if (v < min) {
        return bad(field, absl::StrFormat(">= %d", min), static_cast<double>(v));
    }
    return absl::OkStatus();
}

}  // namespace

absl::Status validate(const PredictorConfig& c) {
    if (!(c.prior_open >= 0.0 && c.prior_open <= 1.0)) {
        return bad("prior_open", "in 0..1", c.prior_open);
    }
    for (auto s :
         {check_slot_length("slot.slot_length", c.slot.slot_length),
          check_count("slot.pseudo_count", c.slot.pseudo_count),
          check_slot_length("pooled.slot_length", c.pooled.slot_length),
          check_count("pooled.group_pseudo_count", c.pooled.group_pseudo_count),
          check_count("pooled.door_pseudo_count", c.pooled.door_pseudo_count),
          check_count("pooled.weekday_pseudo_count", c.pooled.weekday_pseudo_count),
          check_count("pooled.min_pseudo_count", c.pooled.min_pseudo_count),
          check_count("pooled.max_pseudo_count", c.pooled.max_pseudo_count),
          check_min("pooled.half_life", c.pooled.half_life.count(), 0),
          check_min("periodic.max_components", c.periodic.max_components, 1),
          check_min("periodic.max_order", c.periodic.max_order, 0),
          check_min("periodic.default_order", c.periodic.default_order, 0),
          check_min("periodic.min_scored", c.periodic.min_scored, 0),
          check_min("periodic.score_half_life", c.periodic.score_half_life.count(), 0),
          check_min("persistence.max_gap", c.persistence.max_gap.count(), 1),
          check_min("persistence.default_tau", c.persistence.default_tau.count(), 0),
          check_min("persistence.min_pairs", c.persistence.min_pairs, 0),
          check_min("persistence.profile_min_scored", c.persistence.profile_min_scored, 0),
          check_min("persistence.score_half_life", c.persistence.score_half_life.count(), 0),
          check_min("automatic.score_half_life", c.automatic.score_half_life.count(), 0),
          check_min("automatic.min_scored", c.automatic.min_scored, 0),
          check_count("constant.pseudo_count", c.constant.pseudo_count)}) {
        if (!s.ok()) return s;
    }
    if (c.pooled.max_pseudo_count < c.pooled.min_pseudo_count) {
        return bad("pooled.max_pseudo_count",
                   absl::StrFormat(">= pooled.min_pseudo_count (%g)", c.pooled.min_pseudo_count),
                   c.pooled.max_pseudo_count);
    }
    if (c.periodic.max_order > c.periodic.max_components) {
        return bad("periodic.max_order",
                   absl::StrFormat("<= periodic.max_components (%d)", c.periodic.max_components),
                   c.periodic.max_order);
    }
    if (c.periodic.default_order > c.periodic.max_order) {
        return bad("periodic.default_order",
                   absl::StrFormat("<= periodic.max_order (%d)", c.periodic.max_order),
                   c.periodic.default_order);
    }
    return absl::OkStatus();
}

}  // namespace roomwise::prediction
