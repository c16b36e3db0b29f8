#pragma once

#include <optional>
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

/// Filter of MeasurementStore::list_measurements; unset fields match everything.
struct MeasurementFilter {
    std::optional<domain::DoorId> door_id;
    std::optional<domain::RobotId> robot_id;          ///< the robot that relayed it
    std::optional<domain::Timestamp> measured_since;  ///< measured_at >= this
};

/// One page of MeasurementStore::list_measurements (AIP-158).
struct MeasurementPage {
    std::vector<domain::Measurement> measurements;
    std::string next_page_token;  ///< empty on the last page
};

/// Where door measurements go (db::MeasurementRepository and memory::MemoryMeasurementStore
/// implement it; tests/contract/measurement_store_contract.hpp checks both). Broken
/// infrastructure throws (services/ports/store_errors.hpp).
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

    /// Page sizes of list_measurements: 0 asks for the default, larger is capped.
    static constexpr int kDefaultPageSize = 100;
    static constexpr int kMaxPageSize = 5000;

    /// Stored measurements by id (arrival order), keyset-paginated: a walk sees every
    /// measurement stored when it started exactly once. `page_size` as TaskStore::list
    /// (negative INVALID_ARGUMENT), the token opaque (services/ports/page_token.hpp), one the
    /// store did not make INVALID_ARGUMENT.
    virtual absl::StatusOr<MeasurementPage> list_measurements(const MeasurementFilter& filter,
                                                              int page_size,
                                                              const std::string& page_token) = 0;
};

}  // namespace roomwise::services
