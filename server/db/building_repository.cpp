#include "db/building_repository.hpp"

#include <vector>

#include "db/pg_text.hpp"
#include "db/run_transaction.hpp"

namespace roomwise::db {
namespace {

// `IS DISTINCT FROM` guards keep a repeated load from writing (and counting) unchanged rows.
inline constexpr Statement kUpsertRoom{
    "upsert_room",
    "INSERT INTO rooms (id, name, kind, x_min_m, x_max_m, y_min_m, y_max_m)"
    " VALUES ($1, $2, $3, $4, $5, $6, $7)"
    " ON CONFLICT (id) DO UPDATE SET name = EXCLUDED.name, kind = EXCLUDED.kind,"
    "  x_min_m = EXCLUDED.x_min_m, x_max_m = EXCLUDED.x_max_m,"
    "  y_min_m = EXCLUDED.y_min_m, y_max_m = EXCLUDED.y_max_m"
    " WHERE (rooms.name, rooms.kind, rooms.x_min_m, rooms.x_max_m, rooms.y_min_m, rooms.y_max_m)"
    "  IS DISTINCT FROM (EXCLUDED.name, EXCLUDED.kind, EXCLUDED.x_min_m, EXCLUDED.x_max_m,"
    "  EXCLUDED.y_min_m, EXCLUDED.y_max_m)"};

inline constexpr Statement kUpsertDoor{
    "upsert_door",
    "INSERT INTO doors (id, name, x_m, y_m, room_id, init_open_possibility)"
    " VALUES ($1, $2, $3, $4, $5, $6)"
    " ON CONFLICT (id) DO UPDATE SET name = EXCLUDED.name, x_m = EXCLUDED.x_m,"
    "  y_m = EXCLUDED.y_m, room_id = EXCLUDED.room_id,"
    "  init_open_possibility = EXCLUDED.init_open_possibility"
    " WHERE (doors.name, doors.x_m, doors.y_m, doors.room_id, doors.init_open_possibility)"
    "  IS DISTINCT FROM (EXCLUDED.name, EXCLUDED.x_m, EXCLUDED.y_m, EXCLUDED.room_id,"
    "  EXCLUDED.init_open_possibility)"};

inline constexpr Statement kUpsertStation{
    "upsert_station",
    "INSERT INTO charging_stations (id, name, x_m, y_m) VALUES ($1, $2, $3, $4)"
    " ON CONFLICT (id) DO UPDATE SET name = EXCLUDED.name, x_m = EXCLUDED.x_m, y_m = EXCLUDED.y_m"
    " WHERE (charging_stations.name, charging_stations.x_m, charging_stations.y_m)"
    "  IS DISTINCT FROM (EXCLUDED.name, EXCLUDED.x_m, EXCLUDED.y_m)"};

// $1 door, $2 prior, $3/$4 slot starts/ends (time[]), one row per weekday x slot.
inline constexpr Statement kSeedPossibilities{
    "seed_open_possibilities",
    "INSERT INTO open_possibilities"
    " (door_id, weekday, slot_start, slot_end, init_possibility, possibility)"
    " SELECT $1, wd, s.slot_start, s.slot_end, $2, $2"
    " FROM generate_series(1, 7) AS wd,"
    "  unnest($3::time[], $4::time[]) AS s(slot_start, slot_end)"
    " ON CONFLICT (door_id, weekday, slot_start) DO UPDATE"
    "  SET init_possibility = EXCLUDED.init_possibility, possibility = EXCLUDED.possibility"
    "  WHERE open_possibilities.total = 0"
    "  AND open_possibilities.init_possibility IS DISTINCT FROM EXCLUDED.init_possibility"};

inline constexpr Statement kSelectRooms{
    "select_rooms",
    "SELECT id, name, kind, x_min_m, x_max_m, y_min_m, y_max_m FROM rooms ORDER BY id"};
inline constexpr Statement kSelectDoors{
    "select_doors",
    "SELECT id, name, x_m, y_m, room_id, init_open_possibility FROM doors ORDER BY id"};
inline constexpr Statement kSelectStations{
    "select_stations", "SELECT id, name, x_m, y_m FROM charging_stations ORDER BY id"};

}  // namespace

absl::StatusOr<BuildingLoadReport> BuildingRepository::load_building(
    const domain::Building& building, int slot_minutes) {
    if (slot_minutes <= 0 || 1440 % slot_minutes != 0) {
        return absl::InvalidArgumentError("slot_minutes must divide 1440 (a day), got " +
                                          std::to_string(slot_minutes));
    }
    std::vector<std::string> starts;
    std::vector<std::string> ends;
    for (int m = 0; m < 1440; m += slot_minutes) {
        starts.push_back(format_time_of_day(std::chrono::minutes{m}));
        ends.push_back(format_time_of_day(std::chrono::minutes{m + slot_minutes}));
    }
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<BuildingLoadReport> {
        BuildingLoadReport report;
        for (const auto& r : building.rooms) {
            report.rooms += tx.exec(kUpsertRoom, r.id, r.name, r.kind, r.x_min_m, r.x_max_m,
                                    r.y_min_m, r.y_max_m)
                                .affected();
        }
        for (const auto& d : building.doors) {
            report.doors += tx.exec(kUpsertDoor, d.id, d.name, d.position.x_m, d.position.y_m,
                                    d.room_id, d.init_open_possibility)
                                .affected();
        }
        for (const auto& s : building.stations) {
            report.stations +=
                tx.exec(kUpsertStation, s.id, s.name, s.position.x_m, s.position.y_m).affected();
        }
        for (const auto& d : building.doors) {
            report.open_possibilities +=
                tx.exec(kSeedPossibilities, d.id, d.init_open_possibility, starts, ends).affected();
        }
        return report;
    });
}

domain::Building BuildingRepository::read_building() {
    auto conn = pool_.acquire();
    Transaction tx(*conn, Isolation::kRepeatableRead, true);
    domain::Building b;
    for (auto row : tx.exec(kSelectRooms)) {
        b.rooms.push_back({row.get<int>(0), row.get<std::string>(1), row.get<std::string>(2),
                           row.get<double>(3), row.get<double>(4), row.get<double>(5),
                           row.get<double>(6)});
    }
    for (auto row : tx.exec(kSelectDoors)) {
        b.doors.push_back({row.get<int>(0),
                           row.get<std::string>(1),
                           {row.get<double>(2), row.get<double>(3)},
                           row.get<int>(4),
                           row.get<double>(5)});
    }
    for (auto row : tx.exec(kSelectStations)) {
        b.stations.push_back(
            {row.get<int>(0), row.get<std::string>(1), {row.get<double>(2), row.get<double>(3)}});
    }
    tx.commit();
    return b;
}

}  // namespace roomwise::db
