#include "allocator/expected_cost.hpp"

#include <algorithm>
#include <cmath>

#include "domain/task.hpp"

namespace roomwise::allocator {

std::string_view to_string(DispatchPolicy p) {
    switch (p) {
        case DispatchPolicy::kThesis:
            return "thesis";
        case DispatchPolicy::kExpected:
            return "expected";
    }
    return "unknown";
}

std::optional<DispatchPolicy> dispatch_policy_from_string(std::string_view s) {
    if (s == "thesis") return DispatchPolicy::kThesis;
    if (s == "expected") return DispatchPolicy::kExpected;
    return std::nullopt;
}

double delay_value_of(int priority, double waiting_s, const ExpectedCostConfig& c) {
    const int prio = std::clamp(priority, domain::kMinExecutePriority, domain::kMaxExecutePriority);
    return c.delay_value * std::pow(c.priority_factor, prio - domain::kMinExecutePriority) *
           (1.0 + std::max(0.0, waiting_s) / c.aging_s);
}

CostTerms expected_execute_cost(const ExpectedInputs& in) {
    const double p = std::clamp(in.p_success, 0.0, 1.0);
    const double t = std::max(0.0, in.travel_s);
    const double d = std::max(0.0, in.retry_wait_s);
    CostTerms out;
    out.time = t;
    out.possibility = (1.0 - p) * (t + in.delay_value * (d + t));
    out.waiting = in.delay_value * (std::max(0.0, in.start_delay_s) + t);
    return out;
}

}  // namespace roomwise::allocator
