#pragma once

#include "absl/status/status.h"
#include "db/connection_pool.hpp"
#include "domain/time.hpp"
#include "domain/weights.hpp"
#include "services/ports/weights_store.hpp"

namespace roomwise::db {

/// The cost model's weights and thresholds (tables exe_weights, door_weights,
/// charging_station_weights, thresholds; one current row each).
class WeightsRepository final : public services::WeightsStore {
public:
    explicit WeightsRepository(ConnectionPool& pool) : pool_(pool) {}

    /// The stored model; a table without its row contributes the defaults of weights.hpp.
    domain::CostModel get() override;
    /// Replaces all four rows in one transaction. INVALID_ARGUMENT when a threshold is outside
    /// 0..100 percent.
    absl::Status update(const domain::CostModel& model, domain::Timestamp now) override;

private:
    ConnectionPool& pool_;
};

}  // namespace roomwise::db
