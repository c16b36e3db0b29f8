#include "prediction/persistence_model.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace roomwise::prediction {

const std::vector<double>& PersistenceModel::tau_grid_s() {
    static const std::vector<double> grid = {0,    60,   120,  300,  600,   900,   1200, 1800,
                                             2700, 3600, 5400, 7200, 10800, 14400, 28800};
    return grid;
}

PersistenceModel::PersistenceModel(const PredictorConfig& config)
    : config_(config.persistence),
      pooled_(config),
      periodic_(config),
      score_forgetting_(
          std::chrono::duration_cast<std::chrono::seconds>(config.persistence.score_half_life)) {}

void PersistenceModel::reset() {
    pooled_.reset();
    periodic_.reset();
    doors_.clear();
    score_forgetting_.reset();
}

double PersistenceModel::tau_s(domain::DoorId door, bool open) const {
    const auto it = doors_.find(door);
    const double fallback = static_cast<double>(
        std::chrono::duration_cast<std::chrono::seconds>(config_.default_tau).count());
    if (it == doors_.end()) return fallback;
    const int s = open ? 1 : 0;
    if (it->second.pairs[s] < config_.min_pairs) return fallback;
    const auto& score = it->second.score[s];
    std::size_t best = 0;
    for (std::size_t i = 1; i < score.size(); ++i) {
        if (score[i] < score[best]) best = i;
    }
    return tau_grid_s()[best];
}

void PersistenceModel::observe(domain::DoorId door, domain::Timestamp at, bool open) {
    const double t_s = unix_seconds(at);
    const double w = score_forgetting_.weight(t_s, [this](double f) {
        for (auto& [_, d] : doors_) {
            for (auto& v : d.score) {
                for (auto& x : v) x *= f;
            }
        }
    });
    auto [it, fresh] = doors_.try_emplace(door);
    DoorState& d = it->second;
    if (fresh) {
        for (auto& v : d.score) v.assign(tau_grid_s().size(), 0.0);
    }
    const double max_gap_s = std::chrono::duration<double>(config_.max_gap).count();
    const double y = open ? 1.0 : 0.0;
    if (d.has_last && t_s >= d.last_s && t_s - d.last_s <= max_gap_s) {
        const double gap_s = t_s - d.last_s;
        const double prof = profile(door).p_open(door, at);
        const double y0 = d.last_open ? 1.0 : 0.0;
        const int s = d.last_open ? 1 : 0;
        const auto& grid = tau_grid_s();
        for (std::size_t i = 0; i < grid.size(); ++i) {
            const double r = grid[i] > 0.0 ? std::exp(-gap_s / grid[i]) : 0.0;
            const double p = r * y0 + (1.0 - r) * prof;
            d.score[s][i] += w * (p - y) * (p - y);
        }
        ++d.pairs[s];
    }
    if (d.profile_scored > 0 || d.has_last) {
        const double e0 = pooled_.p_open(door, at) - y;
        const double e1 = periodic_.p_open(door, at) - y;
        d.profile_score[0] += w * e0 * e0;
        d.profile_score[1] += w * e1 * e1;
        ++d.profile_scored;
    }
    pooled_.observe(door, at, open);
    periodic_.observe(door, at, open);
    if (!d.has_last || t_s >= d.last_s) {
        d.has_last = true;
        d.last_s = t_s;
        d.last_open = open;
    }
}

const Predictor& PersistenceModel::profile(domain::DoorId door) const {
    const auto it = doors_.find(door);
    if (it == doors_.end() || it->second.profile_scored < config_.profile_min_scored) {
        return pooled_;
    }
    const auto& s = it->second.profile_score;
    if (s[1] < s[0]) return periodic_;
    return pooled_;
}

std::string PersistenceModel::describe(domain::DoorId door) const {
    const auto& prof = profile(door);
    std::string out = std::string("profile ") + std::string(prof.name());
    const std::string inner = prof.describe(door);
    if (!inner.empty()) out += " (" + inner + ")";
    out += ", tau open " + std::to_string(static_cast<int>(tau_s(door, true) / 60)) +
           " min, tau closed " + std::to_string(static_cast<int>(tau_s(door, false) / 60)) + " min";
    return out;
}

double PersistenceModel::rho(domain::DoorId door, double t_s) const {
    const auto it = doors_.find(door);
    if (it == doors_.end() || !it->second.has_last) return 0.0;
    const DoorState& d = it->second;
    const double max_gap_s = std::chrono::duration<double>(config_.max_gap).count();
    if (t_s < d.last_s || t_s - d.last_s > max_gap_s) return 0.0;
    const double tau = tau_s(door, d.last_open);
    return tau > 0.0 ? std::exp(-(t_s - d.last_s) / tau) : 0.0;
}

double PersistenceModel::p_open(domain::DoorId door, domain::Timestamp at) const {
    const double prof = profile(door).p_open(door, at);
    const double r = rho(door, unix_seconds(at));
    if (r <= 0.0) return prof;
    return r * (doors_.at(door).last_open ? 1.0 : 0.0) + (1.0 - r) * prof;
}

double PersistenceModel::p_open_over(domain::DoorId door, domain::Timestamp window_begin,
                                     domain::Timestamp window_end) const {
    const Predictor& prof = profile(door);
    const bool pooled = &prof == &pooled_;
    // rho's inputs (see rho()), once for the window.
    const auto it = doors_.find(door);
    const bool has_last = it != doors_.end() && it->second.has_last;
    const double last_s = has_last ? it->second.last_s : 0.0;
    const double y0 = has_last && it->second.last_open ? 1.0 : 0.0;
    const double tau = has_last ? tau_s(door, it->second.last_open) : 0.0;
    const double max_gap_s = std::chrono::duration<double>(config_.max_gap).count();
    std::int64_t slot = std::numeric_limits<std::int64_t>::min();
    double slot_p = 0.0;
    return trapezoid(window_begin, window_end, [&](domain::Timestamp at) {
        double p;
        if (pooled) {
            const auto key = pooled_.slot_key(at);
            if (key != slot) {
                slot = key;
                slot_p = pooled_.p_open(door, at);
            }
            p = slot_p;
        } else {
            p = prof.p_open(door, at);
        }
        if (!has_last) return p;
        const double t_s = unix_seconds(at);
        if (t_s < last_s || t_s - last_s > max_gap_s) return p;
        const double r = tau > 0.0 ? std::exp(-(t_s - last_s) / tau) : 0.0;
        if (r <= 0.0) return p;
        return r * y0 + (1.0 - r) * p;
    });
}

double PersistenceModel::uncertainty(domain::DoorId door, domain::Timestamp at) const {
    // A fresh measurement is certain about now; the uncertainty returns with the profile's.
    return (1.0 - rho(door, unix_seconds(at))) * profile(door).uncertainty(door, at);
}

}  // namespace roomwise::prediction
