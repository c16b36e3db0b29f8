#include "prediction/predictor.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

namespace roomwise::prediction {

double Predictor::p_open_over(domain::DoorId door, domain::Timestamp window_begin,
                              domain::Timestamp window_end) const {
    if (window_end <= window_begin) return p_open(door, window_begin);
    // The trapezoid rule over one-minute steps: door states last minutes, so a finer step
    // changes nothing and a long window stays cheap (a 2 h window is 121 queries).
    constexpr auto kStep = std::chrono::minutes(1);
    const auto span = window_end - window_begin;
    const auto steps = std::max<long>(1, static_cast<long>(span / kStep));
    const auto step = span / steps;
    double sum = 0.5 * (p_open(door, window_begin) + p_open(door, window_end));
    for (long i = 1; i < steps; ++i) sum += p_open(door, window_begin + step * i);
    return sum / static_cast<double>(steps);
}

std::string Predictor::describe(domain::DoorId) const { return {}; }

void Predictor::rebuild(std::span<const domain::Measurement> measurements) {
    std::vector<const domain::Measurement*> sorted;
    sorted.reserve(measurements.size());
    for (const auto& m : measurements) sorted.push_back(&m);
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) {
        if (a->measured_at != b->measured_at) return a->measured_at < b->measured_at;
        return a->id < b->id;
    });
    reset();
    for (const auto* m : sorted) observe(m->door_id, m->measured_at, m->open);
}

}  // namespace roomwise::prediction
