#include "allocator/cost_functions.hpp"

#include <algorithm>

#include "domain/task.hpp"

namespace roomwise::allocator {

CostTerms execute_cost(const CostInputs& in, const domain::ExecuteWeights& w,
                       double waiting_horizon_s) {
    CostTerms t;
    t.battery = w.battery * in.battery_pct / std::max(1, in.goals);
    // The thesis adds W_waiting x waiting; a long wait must make a task *more* attractive, so
    // the penalty is the time still missing to the horizon. Differences between tasks equal
    // the thesis's linear term (with the sign flipped) while both are inside the horizon.
    t.waiting = w.waiting * std::max(0.0, waiting_horizon_s - std::max(0.0, in.waiting_s));
    t.possibility = w.possibility * (1.0 - std::clamp(in.possibility, 0.0, 1.0));
    const int prio =
        std::clamp(in.priority, domain::kMinExecutePriority, domain::kMaxExecutePriority);
    t.priority = w.priority * static_cast<double>(domain::kMaxExecutePriority - prio);
    return t;
}

CostTerms door_cost(const CostInputs& in, const domain::DoorWeights& w, double staleness_cap_s) {
    CostTerms t;
    t.battery = w.battery * in.battery_pct;
    // Thesis: W_time x (T_last_update - T_now), negative and growing with staleness. Shifted
    // by the cap so it stays a non-negative penalty that a stale door makes small.
    const double stale = std::clamp(in.staleness_s, 0.0, staleness_cap_s);
    t.time = w.time * (staleness_cap_s - stale);
    // Information gain: a door we cannot predict (p near 0.5) is the most useful to measure.
    const double p = std::clamp(in.possibility, 0.0, 1.0);
    t.possibility = w.possibility * (1.0 - 4.0 * p * (1.0 - p));
    t.is_used = in.is_used ? w.is_used : 0.0;
    return t;
}

CostTerms station_cost(const CostInputs& in, const domain::StationWeights& w) {
    CostTerms t;
    t.battery = w.battery * in.battery_pct;
    t.time = w.time * std::max(0.0, in.remaining_s);
    return t;
}

}  // namespace roomwise::allocator
