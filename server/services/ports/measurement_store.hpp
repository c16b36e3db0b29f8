#pragma once

#include <span>

#include "absl/status/statusor.h"
#include "domain/measurement.hpp"
#include "domain/time.hpp"

namespace roomwise::services {

/// What an ingest stored.
struct IngestReport {
    long stored = 0;         ///< measurements inserted
    long unknown_door = 0;   ///< dropped: door id not in the store's doors
    long slots_updated = 0;  ///< open-possibility slots changed
};

/// Where door measurements go (db::MeasurementRepository implements it).
class MeasurementStore {
public:
    virtual ~MeasurementStore() = default;

    /// Stores a batch all-or-nothing and updates the open-possibility slot of each measurement
    /// and each door's status/last_update to its newest measurement. Unknown doors are counted,
    /// not stored.
    virtual absl::StatusOr<IngestReport> ingest(std::span<const domain::Measurement> batch,
                                                domain::Timestamp received_at) = 0;
};

}  // namespace roomwise::services
