#include "prediction/auto_model.hpp"

#include <string>

#include "prediction/periodic_model.hpp"
#include "prediction/persistence_model.hpp"
#include "prediction/pooled_model.hpp"
#include "prediction/slot_model.hpp"

namespace roomwise::prediction {

AutoModel::AutoModel(const PredictorConfig& config)
    : config_(config.automatic),
      forgetting_(
          std::chrono::duration_cast<std::chrono::seconds>(config.automatic.score_half_life)) {
    candidates_.push_back(std::make_unique<PersistenceModel>(config));
    candidates_.push_back(std::make_unique<PooledModel>(config));
    candidates_.push_back(std::make_unique<PeriodicModel>(config));
    candidates_.push_back(std::make_unique<SlotModel>(config));
}

void AutoModel::reset() {
    for (auto& c : candidates_) c->reset();
    scores_.clear();
    forgetting_.reset();
}

void AutoModel::observe(domain::DoorId door, domain::Timestamp at, bool open) {
    const double w = forgetting_.weight(unix_seconds(at), [this](double f) {
        for (auto& [_, s] : scores_) {
            for (auto& b : s.brier) b *= f;
        }
    });
    auto [it, fresh] = scores_.try_emplace(door);
    DoorScore& s = it->second;
    const double y = open ? 1.0 : 0.0;
    if (fresh) {
        s.brier.assign(candidates_.size(), 0.0);
    } else {
        // Only once the door has been seen: a first measurement scores nothing but priors.
        for (std::size_t i = 0; i < candidates_.size(); ++i) {
            const double p = candidates_[i]->p_open(door, at);
            s.brier[i] += w * (p - y) * (p - y);
        }
        ++s.scored;
    }
    for (auto& c : candidates_) c->observe(door, at, open);
}

const Predictor& AutoModel::chosen(domain::DoorId door) const {
    const auto it = scores_.find(door);
    if (it == scores_.end() || it->second.scored < config_.min_scored) return *candidates_[0];
    const auto& b = it->second.brier;
    std::size_t best = 0;
    for (std::size_t i = 1; i < b.size(); ++i) {
        if (b[i] < b[best]) best = i;
    }
    return *candidates_[best];
}

std::string AutoModel::describe(domain::DoorId door) const {
    const auto& c = chosen(door);
    const std::string inner = c.describe(door);
    return std::string(c.name()) + (inner.empty() ? "" : ": " + inner);
}

double AutoModel::p_open(domain::DoorId door, domain::Timestamp at) const {
    return chosen(door).p_open(door, at);
}

double AutoModel::p_open_over(domain::DoorId door, domain::Timestamp window_begin,
                              domain::Timestamp window_end) const {
    return chosen(door).p_open_over(door, window_begin, window_end);
}

double AutoModel::uncertainty(domain::DoorId door, domain::Timestamp at) const {
    return chosen(door).uncertainty(door, at);
}

}  // namespace roomwise::prediction
