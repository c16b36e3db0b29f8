#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "db/connection_pool.hpp"
#include "domain/measurement.hpp"
#include "services/ports/measurement_store.hpp"

namespace roomwise::db {

/// Settings of the open-possibility learning.
struct MeasurementRepositoryConfig {
    /// Pseudo-count k of the Beta prior: possibility = (k * init + opened) / (k + total)
    /// (domain::learned_possibility). > 0.
    double prior_pseudo_count = 4.0;
};

using services::IngestReport;

struct MeasurementFilter {
    std::optional<domain::DoorId> door_id;
    std::optional<domain::RobotId> robot_id;  ///< the robot that relayed it
    std::optional<domain::Timestamp> measured_since;  ///< measured_at >= this
};

using services::ImportedMeasurement;

struct MeasurementPage {
    std::vector<domain::Measurement> measurements;
    std::string next_page_token;  ///< empty on the last page
};

/// Measurement results and the open-possibility statistics they feed.
class MeasurementRepository final : public services::MeasurementStore {
public:
    explicit MeasurementRepository(ConnectionPool& pool, MeasurementRepositoryConfig config = {});

    /// Stores a batch in one transaction (one multi-row insert from arrays), then updates the
    /// open_possibilities slot (door, ISO weekday, UTC time of day) of each measurement and each
    /// door's status/last_update to its newest measurement. Unknown doors are counted, not stored.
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
                                                      int page_size, const std::string& page_token);

private:
    ConnectionPool& pool_;
    MeasurementRepositoryConfig config_;
};

}  // namespace roomwise::db
