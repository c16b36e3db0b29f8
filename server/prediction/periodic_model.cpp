#include "prediction/periodic_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "prediction/shrinkage.hpp"

namespace roomwise::prediction {
namespace {
constexpr double kWeek_s = 7.0 * 86400.0;

/// The phase of t in a period of 1 week / k, in radians; fmod first so that unix times of
/// 1.7e9 s keep their precision.
double phase(double t_s, int k) {
    const double period_s = kWeek_s / k;
    return 2.0 * std::numbers::pi * std::fmod(t_s, period_s) / period_s;
}
}  // namespace

PeriodicModel::PeriodicModel(const PredictorConfig& config)
    : config_(config.periodic),
      prior_(config.prior_open),
      score_forgetting_(
          std::chrono::duration_cast<std::chrono::seconds>(config.periodic.score_half_life)) {}

void PeriodicModel::reset() {
    doors_.clear();
    score_forgetting_.reset();
}

void PeriodicModel::rank(DoorState& d) {
    d.ranked.clear();
    if (d.n <= 0.0) return;
    const double mu = d.sum / d.n;
    d.ranked.reserve(d.rot.size());
    for (std::size_t i = 0; i < d.rot.size(); ++i) {
        const auto gamma = (d.s_rot[i] - mu * d.rot[i]) / d.n;
        d.ranked.push_back({std::abs(gamma), static_cast<int>(i) + 1, std::arg(gamma)});
    }
    // Strongest first; ties to the longer period so the choice does not depend on rounding.
    std::stable_sort(d.ranked.begin(), d.ranked.end(),
                     [](const auto& a, const auto& b) { return a.amplitude > b.amplitude; });
}

void PeriodicModel::predict_up_to(const DoorState& d, double t_s, int top,
                                  std::vector<double>& out) const {
    out.assign(static_cast<std::size_t>(top) + 1, prior_);
    if (d.n <= 0.0) return;
    double v = d.sum / d.n;
    out[0] = std::clamp(v, 0.0, 1.0);
    for (int m = 1; m <= top && m <= static_cast<int>(d.ranked.size()); ++m) {
        const auto& c = d.ranked[static_cast<std::size_t>(m - 1)];
        v += 2.0 * c.amplitude * std::cos(phase(t_s, c.k) + c.arg);
        out[static_cast<std::size_t>(m)] = std::clamp(v, 0.0, 1.0);
    }
}

int PeriodicModel::best_order(const DoorState& d) const {
    if (d.scored < config_.min_scored) return config_.default_order;
    int best = config_.default_order;
    for (int m = 0; m <= config_.max_order; ++m) {
        if (d.score[static_cast<std::size_t>(m)] < d.score[static_cast<std::size_t>(best)])
            best = m;
    }
    return best;
}

int PeriodicModel::order_of(domain::DoorId door) const {
    const auto it = doors_.find(door);
    return it == doors_.end() ? config_.default_order : best_order(it->second);
}

std::string PeriodicModel::describe(domain::DoorId door) const {
    return "order " + std::to_string(order_of(door));
}

void PeriodicModel::observe(domain::DoorId door, domain::Timestamp at, bool open) {
    const double t_s = unix_seconds(at);
    const double w = score_forgetting_.weight(t_s, [this](double f) {
        for (auto& [_, d] : doors_) {
            for (auto& s : d.score) s *= f;
            d.score_weight *= f;
        }
    });
    auto [it, fresh] = doors_.try_emplace(door);
    DoorState& d = it->second;
    const auto kc = static_cast<std::size_t>(config_.max_components);
    if (fresh) {
        d.s_rot.assign(kc, {});
        d.rot.assign(kc, {});
        d.score.assign(static_cast<std::size_t>(config_.max_order) + 1, 0.0);
    }
    const double y = open ? 1.0 : 0.0;
    // Held-out score first: each order predicts this measurement before it is learned.
    if (d.n > 0.0) {
        std::vector<double> p;
        predict_all(d, t_s, p);
        for (std::size_t m = 0; m < p.size(); ++m) d.score[m] += w * (p[m] - y) * (p[m] - y);
        d.score_weight += w;
        ++d.scored;
    }
    d.n += 1.0;
    d.sum += y;
    for (std::size_t i = 0; i < kc; ++i) {
        const auto r = std::polar(1.0, -phase(t_s, static_cast<int>(i) + 1));
        d.rot[i] += r;
        d.s_rot[i] += y * r;
    }
    rank(d);
}

double PeriodicModel::p_open(domain::DoorId door, domain::Timestamp at) const {
    const auto it = doors_.find(door);
    if (it == doors_.end()) return prior_;
    // Only the orders up to the chosen one: the sum is the same, term by term.
    const int order = best_order(it->second);
    std::vector<double> p;
    predict_up_to(it->second, unix_seconds(at), order, p);
    return p[static_cast<std::size_t>(order)];
}

double PeriodicModel::uncertainty(domain::DoorId door, domain::Timestamp at) const {
    const auto it = doors_.find(door);
    // A component is estimated from all n measurements, but each hour of the week is seen by
    // about n / 168 of them; that is the evidence behind one prediction.
    const double n = it == doors_.end() ? 0.0 : it->second.n / 168.0;
    return estimate_sd(p_open(door, at), n);
}

}  // namespace roomwise::prediction
