#pragma once

#include <optional>

#include "db/connection_pool.hpp"
#include "domain/time.hpp"

namespace roomwise::db {

/// The parameters of a simulated clock: time = epoch + speed x (wall - wall_anchor).
struct SimClockRecord {
    domain::Timestamp epoch{};
    domain::Timestamp wall_anchor{};
    double speed = 1.0;
    /// The --sim-epoch the clock was started with; nullopt: none (or stored before 0004).
    std::optional<domain::Timestamp> requested_epoch;
};

/// The simulated clock in use, so a restarted server continues its simulated time.
class SimClockRepository {
public:
    explicit SimClockRepository(ConnectionPool& pool) : pool_(pool) {}

    /// The stored clock, nullopt when none was stored yet.
    std::optional<SimClockRecord> get();
    /// Replaces the stored clock.
    void put(const SimClockRecord& clock);

private:
    ConnectionPool& pool_;
};

}  // namespace roomwise::db
