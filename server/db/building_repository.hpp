#pragma once

#include "absl/status/statusor.h"
#include "db/connection_pool.hpp"
#include "domain/building.hpp"

namespace roomwise::db {

/// What a building load changed (rows inserted or updated; 0 everywhere on a repeated load).
struct BuildingLoadReport {
    long rooms = 0;
    long doors = 0;
    long stations = 0;
    long open_possibilities = 0;
};

/// Stores the semantic layer of a building (rooms, doors, stations) and seeds the door open
/// possibility table.
class BuildingRepository {
public:
    explicit BuildingRepository(ConnectionPool& pool) : pool_(pool) {}

    /// Idempotent upsert in one transaction (a failure leaves the database unchanged):
    /// rooms/doors/stations inserted or updated by id (a door's measured status and is_used, a
    /// station's state are kept); open_possibilities get one row per door x ISO weekday x slot
    /// of `slot_minutes` (UTC) with the door's prior. Learned rows (total > 0) are never
    /// overwritten; unlearned rows follow a changed prior. Rows absent from `building` are kept.
    /// INVALID_ARGUMENT if `slot_minutes` does not divide a day or a row breaks a constraint
    /// (e.g. a door in an unknown room: FAILED_PRECONDITION).
    absl::StatusOr<BuildingLoadReport> load_building(const domain::Building& building,
                                                     int slot_minutes = 60);

    /// The building as stored (name empty: the database does not keep it).
    domain::Building read_building();

private:
    ConnectionPool& pool_;
};

}  // namespace roomwise::db
