#include "db/sim_clock_repository.hpp"

#include "db/transaction.hpp"

namespace roomwise::db {
namespace {

inline constexpr Statement kSelectSimClock{
    "select_sim_clock", "SELECT epoch, wall_anchor, speed, requested_epoch FROM sim_clock WHERE id = 1"};
inline constexpr Statement kUpsertSimClock{
    "upsert_sim_clock",
    "INSERT INTO sim_clock (id, epoch, wall_anchor, speed, requested_epoch, updated_at)"
    " VALUES (1, $1, $2, $3, $4, now())"
    " ON CONFLICT (id) DO UPDATE SET epoch = EXCLUDED.epoch, wall_anchor = EXCLUDED.wall_anchor,"
    " speed = EXCLUDED.speed, requested_epoch = EXCLUDED.requested_epoch,"
    " updated_at = EXCLUDED.updated_at"};

}  // namespace

std::optional<SimClockRecord> SimClockRepository::get() {
    auto conn = pool_.acquire();
    auto r = conn->exec(kSelectSimClock);
    if (r.empty()) return std::nullopt;
    return SimClockRecord{r[0].get<domain::Timestamp>(0), r[0].get<domain::Timestamp>(1),
                          r[0].get<double>(2), r[0].get<std::optional<domain::Timestamp>>(3)};
}

void SimClockRepository::put(const SimClockRecord& c) {
    auto conn = pool_.acquire();
    conn->exec(kUpsertSimClock, c.epoch, c.wall_anchor, c.speed, c.requested_epoch);
}

}  // namespace roomwise::db
