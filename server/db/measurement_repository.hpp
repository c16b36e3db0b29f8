#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "db/connection_pool.hpp"
#include "domain/measurement.hpp"
#include "domain/open_possibility_learning.hpp"
#include "services/ports/measurement_store.hpp"

namespace roomwise::db {

using services::IngestReport;

using services::ImportedMeasurement;
using services::MeasurementFilter;
using services::MeasurementPage;

/// Measurement results and the open-possibility statistics they feed. The table stores each
/// slot's counts; which slot a measurement counts in (domain::week_slot_of) and the possibility
/// of its counts (domain::learned_possibility) are computed here, in C++, not in SQL.
class MeasurementRepository final : public services::MeasurementStore {
public:
    /// `learning`: the slots the open_possibilities table was built with
    /// (BuildingRepository::load_building's slot_minutes) and the prior's pseudo-count.
    /// Throws std::invalid_argument for a slot length that does not divide a day or k < 0.
    explicit MeasurementRepository(ConnectionPool& pool, domain::PossibilityLearning learning = {});

    /// Stores a batch in one transaction (one multi-row insert from arrays), adds each stored
    /// measurement to its slot's counts (door, ISO weekday, UTC time of day), writes each touched
    /// slot's possibility, and moves each door's status/last_update to its newest measurement.
    /// Unknown doors are counted, not stored. FAILED_PRECONDITION, storing nothing, when the
    /// table lacks a slot the measurements belong to (it was built with other slot lengths).
    absl::StatusOr<IngestReport> ingest(std::span<const domain::Measurement> batch,
                                        domain::Timestamp received_at) override;
    /// The slow path, one row and one commit (benchmark baseline); same effect as ingest.
    absl::StatusOr<IngestReport> ingest_one(const domain::Measurement& m,
                                            domain::Timestamp received_at);

    /// MeasurementStore::import_history in one transaction (a multi-row insert from arrays
    /// with ON CONFLICT on the (source, source_id) index of migration 0006).
    absl::StatusOr<std::vector<ImportedMeasurement>> import_history(
        const std::string& source, std::span<const ImportedMeasurement> batch,
        domain::Timestamp received_at) override;

    /// Measurements by id (arrival order), keyset-paginated like TaskRepository::list.
    absl::StatusOr<MeasurementPage> list_measurements(const MeasurementFilter& filter,
                                                      int page_size,
                                                      const std::string& page_token) override;

private:
    ConnectionPool& pool_;
    domain::PossibilityLearning learning_;
};

}  // namespace roomwise::db
