#pragma once

#include <span>
#include <string>
#include <vector>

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

/// One reading of imported history (a door-contact or access-control log), with the id the
/// source gave it.
struct ImportedMeasurement {
    std::string source_id;
    domain::DoorId door_id = 0;
    domain::Timestamp measured_at{};
    bool open = false;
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

    /// Stores imported history of `source` all-or-nothing and updates the open possibilities
    /// and door statuses as ingest does. A (source, source_id) stored before (in this or an
    /// earlier import, across restarts) is skipped, as are unknown doors. Returns the readings
    /// stored now.
    virtual absl::StatusOr<std::vector<ImportedMeasurement>> import_history(
        const std::string& source, std::span<const ImportedMeasurement> batch,
        domain::Timestamp received_at) = 0;
};

}  // namespace roomwise::services
