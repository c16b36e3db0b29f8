#include "db/weights_repository.hpp"

#include "db/run_transaction.hpp"

namespace roomwise::db {
namespace {

inline constexpr Statement kSelectExecute{
    "select_exe_weights",
    "SELECT battery, waiting, possibility, priority, threshold FROM exe_weights WHERE id = 1"};
inline constexpr Statement kSelectDoor{
    "select_door_weights",
    "SELECT battery, time, possibility, is_used FROM door_weights WHERE id = 1"};
inline constexpr Statement kSelectStation{
    "select_charging_station_weights",
    "SELECT battery, time FROM charging_station_weights WHERE id = 1"};
inline constexpr Statement kSelectThresholds{
    "select_thresholds",
    "SELECT charging_battery_pct, reserve_battery_pct, charge_target_pct, gather_enabled"
    " FROM thresholds WHERE id = 1"};

inline constexpr Statement kUpsertExecute{
    "upsert_exe_weights",
    "INSERT INTO exe_weights (id, battery, waiting, possibility, priority, threshold, updated_at)"
    " VALUES (1, $1, $2, $3, $4, $5, $6) ON CONFLICT (id) DO UPDATE SET"
    " battery = EXCLUDED.battery, waiting = EXCLUDED.waiting,"
    " possibility = EXCLUDED.possibility, priority = EXCLUDED.priority,"
    " threshold = EXCLUDED.threshold, updated_at = EXCLUDED.updated_at"};
inline constexpr Statement kUpsertDoor{
    "upsert_door_weights",
    "INSERT INTO door_weights (id, battery, time, possibility, is_used, updated_at)"
    " VALUES (1, $1, $2, $3, $4, $5) ON CONFLICT (id) DO UPDATE SET"
    " battery = EXCLUDED.battery, time = EXCLUDED.time, possibility = EXCLUDED.possibility,"
    " is_used = EXCLUDED.is_used, updated_at = EXCLUDED.updated_at"};
inline constexpr Statement kUpsertStation{
    "upsert_charging_station_weights",
    "INSERT INTO charging_station_weights (id, battery, time, updated_at)"
    " VALUES (1, $1, $2, $3) ON CONFLICT (id) DO UPDATE SET"
    " battery = EXCLUDED.battery, time = EXCLUDED.time, updated_at = EXCLUDED.updated_at"};
inline constexpr Statement kUpsertThresholds{
    "upsert_thresholds",
    "INSERT INTO thresholds (id, charging_battery_pct, reserve_battery_pct, charge_target_pct,"
    " gather_enabled, updated_at) VALUES (1, $1, $2, $3, $4, $5) ON CONFLICT (id) DO UPDATE SET"
    " charging_battery_pct = EXCLUDED.charging_battery_pct,"
    " reserve_battery_pct = EXCLUDED.reserve_battery_pct,"
    " charge_target_pct = EXCLUDED.charge_target_pct,"
    " gather_enabled = EXCLUDED.gather_enabled, updated_at = EXCLUDED.updated_at"};

}  // namespace

domain::CostModel WeightsRepository::get() {
    auto conn = pool_.acquire();
    Transaction tx(*conn, Isolation::kRepeatableRead, /*read_only=*/true);
    domain::CostModel m;
    if (auto r = tx.exec(kSelectExecute); !r.empty()) {
        m.execute = {r[0].get<double>(0), r[0].get<double>(1), r[0].get<double>(2),
                     r[0].get<double>(3), r[0].get<double>(4)};
    }
    if (auto r = tx.exec(kSelectDoor); !r.empty()) {
        m.door = {r[0].get<double>(0), r[0].get<double>(1), r[0].get<double>(2),
                  r[0].get<double>(3)};
    }
    if (auto r = tx.exec(kSelectStation); !r.empty()) {
        m.station = {r[0].get<double>(0), r[0].get<double>(1)};
    }
    if (auto r = tx.exec(kSelectThresholds); !r.empty()) {
        m.thresholds = {r[0].get<double>(0), r[0].get<double>(1), r[0].get<double>(2),
                        r[0].get<bool>(3)};
    }
    tx.commit();
    return m;
}

absl::Status WeightsRepository::update(const domain::CostModel& m, domain::Timestamp now) {
    return run_transaction(pool_, [&](Transaction& tx) -> absl::Status {
        const auto& e = m.execute;
        tx.exec(kUpsertExecute, e.battery, e.waiting, e.possibility, e.priority, e.threshold, now);
        const auto& d = m.door;
        tx.exec(kUpsertDoor, d.battery, d.time, d.possibility, d.is_used, now);
        tx.exec(kUpsertStation, m.station.battery, m.station.time, now);
        const auto& t = m.thresholds;
        tx.exec(kUpsertThresholds, t.charging_battery_pct, t.reserve_battery_pct,
                t.charge_target_pct, t.gather_enabled, now);
        return absl::OkStatus();
    });
}

}  // namespace roomwise::db
