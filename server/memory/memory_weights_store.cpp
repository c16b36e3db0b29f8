#include "memory/memory_weights_store.hpp"

#include <string>
#include <utility>

namespace roomwise::memory {

domain::CostModel MemoryWeightsStore::get() {
    std::lock_guard lock(mu_);
    return model_;
}

absl::Status MemoryWeightsStore::update(const domain::CostModel& model, domain::Timestamp) {
    // The thresholds table's CHECK constraints (23514 -> INVALID_ARGUMENT).
    const std::pair<const char*, double> pcts[] = {
        {"charging_battery_pct", model.thresholds.charging_battery_pct},
        {"reserve_battery_pct", model.thresholds.reserve_battery_pct},
        {"charge_target_pct", model.thresholds.charge_target_pct}};
    for (const auto& [name, v] : pcts) {
        if (!(v >= 0.0 && v <= 100.0)) {
            return absl::InvalidArgumentError(std::string("thresholds.") + name +
                                              " must be 0..100 percent, got " + std::to_string(v));
        }
    }
    std::lock_guard lock(mu_);
    model_ = model;
    return absl::OkStatus();
}

}  // namespace roomwise::memory
