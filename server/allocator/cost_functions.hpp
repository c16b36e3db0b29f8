#pragma once

#include "allocator/decision.hpp"
#include "domain/weights.hpp"

namespace roomwise::allocator {

/// The cost equations as implemented; pure, so tests and the dashboard can evaluate them.
/// Every term is a non-negative penalty: a favourable factor lowers the cost.
/// Formulas, units and the deviations from the thesis: docs/cost-model.md.

/// Eq. 3.2, a large execute task. Reads battery_pct, goals (n >= 1), waiting_s, possibility
/// (product of the open possibilities of the doors passed, 0..1) and priority (2..4, clamped).
/// `waiting_horizon_s` (> 0): waiting beyond it earns no further bonus.
[[nodiscard]] CostTerms execute_cost(const CostInputs& in, const domain::ExecuteWeights& w,
                                     double waiting_horizon_s);

/// Eq. 3.3, a gather task to one door (n = 1). Reads battery_pct, staleness_s (seconds since the
/// door's last update, capped at `staleness_cap_s` > 0), possibility (p of the door at arrival)
/// and is_used.
[[nodiscard]] CostTerms door_cost(const CostInputs& in, const domain::DoorWeights& w,
                                  double staleness_cap_s);

/// Eq. 3.4, a charging station (n = 1). Reads battery_pct and remaining_s.
[[nodiscard]] CostTerms station_cost(const CostInputs& in, const domain::StationWeights& w);

}  // namespace roomwise::allocator
