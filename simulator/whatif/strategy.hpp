#pragma once

#include <string>

#include "absl/status/statusor.h"
#include "domain/weights.hpp"

namespace roomwise::whatif {

/// The weights a roomwise-eval strategy runs with, from the server's `defaults`
/// (scripts/roomwise-eval, weights_for; docs/evaluation.md "Strategies"):
///   aware, oracle  the defaults (the oracle differs in its table, not its weights);
///   blind          execute.possibility = door.possibility = 0, no gather tasks;
///   nearest        execute {battery 1, waiting 0, possibility 0, priority 0, threshold 1e6},
///                  no gather tasks;
///   sweep-pN       the defaults with execute.possibility = N.
/// INVALID_ARGUMENT for any other name.
[[nodiscard]] absl::StatusOr<domain::CostModel> weights_for(const std::string& strategy,
                                                            const domain::CostModel& defaults);

/// Whether `strategy` allocates with the ground truth (the oracle).
[[nodiscard]] inline bool is_oracle(const std::string& strategy) { return strategy == "oracle"; }

}  // namespace roomwise::whatif
