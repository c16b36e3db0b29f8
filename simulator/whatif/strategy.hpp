#pragma once

#include <string>

#include "absl/status/statusor.h"
#include "domain/weights.hpp"

namespace roomwise::whatif {

/// The weights a roomwise-eval strategy runs with, from the server's `defaults`
/// (scripts/roomwise-eval, weights_for; docs/evaluation.md "Strategies"):
///   aware, oracle, state-oracle  the defaults (the oracle differs in its table, the
///                  state-oracle in its door sensors, not in their weights);
///   blind          execute.possibility = door.possibility = 0, no gather tasks;
///   nearest        execute {battery 1, waiting 0, possibility 0, priority 0, threshold 1e6},
///                  no gather tasks;
///   sweep-pN       the defaults with execute.possibility = N.
/// INVALID_ARGUMENT for any other name.
[[nodiscard]] absl::StatusOr<domain::CostModel> weights_for(const std::string& strategy,
                                                            const domain::CostModel& defaults);

/// Whether `strategy` allocates with the ground truth (the oracle).
[[nodiscard]] inline bool is_oracle(const std::string& strategy) { return strategy == "oracle"; }

/// Whether `strategy` knows every door's current state (issue 18's true upper bound): a contact
/// sensor on every door reports its state at each door broadcast, through the fixed-sensor path
/// (FleetRecorder::report_sensor_readings, the server's ReportDoorStates), as a building with
/// sensors on its doors would. The weights are aware's.
[[nodiscard]] inline bool is_state_oracle(const std::string& strategy) {
    return strategy == "state-oracle";
}

}  // namespace roomwise::whatif
