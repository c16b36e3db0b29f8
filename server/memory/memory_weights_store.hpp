#pragma once

#include <mutex>

#include "services/ports/weights_store.hpp"

namespace roomwise::memory {

/// services::WeightsStore in process memory, with the semantics of db::WeightsRepository
/// (tests/contract/weights_store_contract.hpp): the defaults until the first update, an update
/// replaces the whole model or, with a threshold outside 0..100 percent, nothing. Thread-safe.
class MemoryWeightsStore final : public services::WeightsStore {
public:
    domain::CostModel get() override;
    absl::Status update(const domain::CostModel& model, domain::Timestamp now) override;

private:
    std::mutex mu_;
    domain::CostModel model_;
};

}  // namespace roomwise::memory
