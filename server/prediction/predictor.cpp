#include "prediction/predictor.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

namespace roomwise::prediction {

double Predictor::p_open_over(domain::DoorId door, domain::Timestamp window_begin,
                              domain::Timestamp window_end) const {
    return trapezoid(window_begin, window_end,
                     [&](domain::Timestamp t) { return p_open(door, t); });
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
