#pragma once

#include "absl/status/status.h"
#include "domain/time.hpp"
#include "domain/weights.hpp"

namespace roomwise::services {

/// Where the cost model's weights and thresholds are kept, changeable at run time
/// (db::WeightsRepository and memory::MemoryWeightsStore implement it; tests/contract checks
/// both). Broken infrastructure throws (services/ports/store_errors.hpp). Thread-safe.
class WeightsStore {
public:
    virtual ~WeightsStore() = default;

    /// The stored model; what was never stored is the defaults of domain/weights.hpp.
    virtual domain::CostModel get() = 0;
    /// Replaces the whole model at once. INVALID_ARGUMENT, and nothing changes, when a threshold
    /// is outside 0..100 percent (the finer checks are the API's, api::validate).
    virtual absl::Status update(const domain::CostModel& model, domain::Timestamp now) = 0;
};

}  // namespace roomwise::services
