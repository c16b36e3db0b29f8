#include "prediction/constant_model.hpp"

#include "prediction/shrinkage.hpp"

namespace roomwise::prediction {

ConstantModel::ConstantModel(const PredictorConfig& config)
    : prior_(config.prior_open), k_(config.constant.pseudo_count) {}

void ConstantModel::observe(domain::DoorId door, domain::Timestamp, bool open) {
    auto& c = counts_[door];
    ++c.total;
    if (open) ++c.opened;
}

double ConstantModel::p_open(domain::DoorId door, domain::Timestamp) const {
    const auto it = counts_.find(door);
    if (it == counts_.end()) return prior_;
    return shrink(prior_, k_, static_cast<double>(it->second.opened),
                  static_cast<double>(it->second.total));
}

double ConstantModel::uncertainty(domain::DoorId door, domain::Timestamp at) const {
    const auto it = counts_.find(door);
    const double n = it == counts_.end() ? 0.0 : static_cast<double>(it->second.total);
    return estimate_sd(p_open(door, at), k_ + n);
}

}  // namespace roomwise::prediction
