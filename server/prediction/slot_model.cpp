#include "prediction/slot_model.hpp"

#include "domain/open_possibility_learning.hpp"
#include "domain/week_slot.hpp"
#include "prediction/shrinkage.hpp"

namespace roomwise::prediction {

SlotModel::SlotModel(const PredictorConfig& config)
    : config_(config.slot),
      prior_(config.prior_open),
      slots_per_day_(static_cast<int>(1440 / config.slot.slot_length.count())) {}

std::size_t SlotModel::cell_of(domain::Timestamp at) const {
    return static_cast<std::size_t>(
        domain::week_index(domain::week_slot_of(at, config_.slot_length), slots_per_day_));
}

void SlotModel::observe(domain::DoorId door, domain::Timestamp at, bool open) {
    auto& cells = cells_[door];
    if (cells.empty()) cells.resize(static_cast<std::size_t>(7 * slots_per_day_));
    auto& c = cells[cell_of(at)];
    ++c.total;
    if (open) ++c.opened;
}

const SlotModel::Cell* SlotModel::find(domain::DoorId door, domain::Timestamp at) const {
    const auto it = cells_.find(door);
    if (it == cells_.end()) return nullptr;
    return &it->second[cell_of(at)];
}

double SlotModel::p_open(domain::DoorId door, domain::Timestamp at) const {
    const Cell* c = find(door, at);
    if (c == nullptr || config_.pseudo_count + static_cast<double>(c->total) <= 0.0) return prior_;
    // The very formula of the server's table, so the baseline's numbers are today's.
    return domain::learned_possibility(prior_, c->opened, c->total, config_.pseudo_count);
}

double SlotModel::uncertainty(domain::DoorId door, domain::Timestamp at) const {
    const Cell* c = find(door, at);
    const double n = c == nullptr ? 0.0 : static_cast<double>(c->total);
    return estimate_sd(p_open(door, at), config_.pseudo_count + n);
}

}  // namespace roomwise::prediction
