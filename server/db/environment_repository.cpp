#include "db/environment_repository.hpp"

#include "db/row_mapping.hpp"
#include "db/run_transaction.hpp"

namespace roomwise::db {
namespace {

inline constexpr Statement kSelectRooms{
    "select_rooms",
    "SELECT id, name, kind, x_min_m, x_max_m, y_min_m, y_max_m FROM rooms ORDER BY id"};
inline constexpr Statement kSelectDoors{
    "select_door_states", "SELECT " ROOMWISE_DOOR_STATE_COLUMNS " FROM doors ORDER BY id"};
inline constexpr Statement kSelectStations{"select_station_states",
                                           "SELECT " ROOMWISE_STATION_STATE_COLUMNS
                                           " FROM charging_stations ORDER BY id"};
// A robot's factsheet, if it sent one, in the same row (columns 7..20; robot_id NULL: none).
inline constexpr Statement kSelectRobots{
    "select_robots",
    "SELECT r.id, r.last_battery_pct, r.x_m, r.y_m, r.yaw_rad, r.connected, r.last_seen,"
    "  f.robot_id, f.protocol, f.protocol_version, f.manufacturer, f.serial_number,"
    "  f.series_name, f.series_description, f.agv_kinematic, f.agv_class, f.max_speed_mps,"
    "  f.max_load_kg, f.localization_types, f.navigation_types, f.supported_actions,"
    "  f.received_at"
    " FROM robots r LEFT JOIN robot_factsheets f ON f.robot_id = r.id ORDER BY r.id"};
// Only for a known robot (none inserted otherwise: NOT_FOUND); replaces the whole row.
inline constexpr Statement kUpsertRobotFactsheet{
    "upsert_robot_factsheet",
    "INSERT INTO robot_factsheets (robot_id, protocol, protocol_version, manufacturer,"
    "  serial_number, series_name, series_description, agv_kinematic, agv_class, max_speed_mps,"
    "  max_load_kg, localization_types, navigation_types, supported_actions, received_at)"
    " SELECT $1::text, $2::text, $3::text, $4::text, $5::text, $6::text, $7::text, $8::text,"
    "  $9::text, $10::float8, $11::float8, $12::text[], $13::text[], $14::text[],"
    "  $15::timestamptz"
    " WHERE EXISTS (SELECT 1 FROM robots WHERE id = $1)"
    " ON CONFLICT (robot_id) DO UPDATE SET protocol = EXCLUDED.protocol,"
    "  protocol_version = EXCLUDED.protocol_version, manufacturer = EXCLUDED.manufacturer,"
    "  serial_number = EXCLUDED.serial_number, series_name = EXCLUDED.series_name,"
    "  series_description = EXCLUDED.series_description,"
    "  agv_kinematic = EXCLUDED.agv_kinematic, agv_class = EXCLUDED.agv_class,"
    "  max_speed_mps = EXCLUDED.max_speed_mps, max_load_kg = EXCLUDED.max_load_kg,"
    "  localization_types = EXCLUDED.localization_types,"
    "  navigation_types = EXCLUDED.navigation_types,"
    "  supported_actions = EXCLUDED.supported_actions, received_at = EXCLUDED.received_at"};
inline constexpr Statement kSelectPossibilities{
    "select_open_possibilities",
    "SELECT door_id, weekday, slot_start, slot_end, init_possibility, possibility, opened, total"
    " FROM open_possibilities"
    " WHERE ($1::int IS NULL OR door_id = $1) AND ($2::int IS NULL OR weekday = $2)"
    " ORDER BY door_id, weekday, slot_start"};
inline constexpr Statement kUpdateStation{
    "update_station_state",
    "UPDATE charging_stations SET status = $2, robot_id = $3, battery_level_pct = $4,"
    " remaining_s = $5, updated_at = $6 WHERE id = $1"};
inline constexpr Statement kUpsertRobot{
    "upsert_robot",
    "INSERT INTO robots (id, last_battery_pct, x_m, y_m, yaw_rad, connected, last_seen)"
    " VALUES ($1, $2, $3, $4, $5, $6, $7)"
    " ON CONFLICT (id) DO UPDATE SET last_battery_pct = EXCLUDED.last_battery_pct,"
    "  x_m = EXCLUDED.x_m, y_m = EXCLUDED.y_m, yaw_rad = EXCLUDED.yaw_rad,"
    "  connected = EXCLUDED.connected, last_seen = EXCLUDED.last_seen"};
// Heartbeats of many robots in one statement (arrays zipped by unnest).
inline constexpr Statement kUpdateHeartbeats{
    "update_heartbeats",
    "UPDATE robots AS r SET last_battery_pct = v.battery, x_m = v.x, y_m = v.y, yaw_rad = v.yaw,"
    "  connected = true, last_seen = $6"
    " FROM unnest($1::text[], $2::float8[], $3::float8[], $4::float8[], $5::float8[])"
    "  AS v(id, battery, x, y, yaw)"
    " WHERE r.id = v.id"};
// Only robots not heard of since `$1`: a second server's robots keep their flag.
inline constexpr Statement kMarkStaleRobotsDisconnected{
    "mark_stale_robots_disconnected",
    "UPDATE robots SET connected = false WHERE connected AND last_seen < $1"};
inline constexpr Statement kSetRobotConnected{
    "set_robot_connected", "UPDATE robots SET connected = $2, last_seen = $3 WHERE id = $1"};

/// The factsheet columns of kSelectRobots, from `first` on.
domain::RobotFactsheet factsheet_from_row(const Row& row, int first) {
    domain::RobotFactsheet f;
    int c = first;
    f.protocol = row.get<std::string>(c++);
    f.protocol_version = row.get<std::string>(c++);
    f.manufacturer = row.get<std::string>(c++);
    f.serial_number = row.get<std::string>(c++);
    f.series_name = row.get<std::string>(c++);
    f.series_description = row.get<std::string>(c++);
    f.agv_kinematic = row.get<std::string>(c++);
    f.agv_class = row.get<std::string>(c++);
    f.max_speed_mps = row.get<std::optional<double>>(c++);
    f.max_load_kg = row.get<std::optional<double>>(c++);
    f.localization_types = row.get<std::vector<std::string>>(c++);
    f.navigation_types = row.get<std::vector<std::string>>(c++);
    f.supported_actions = row.get<std::vector<std::string>>(c++);
    f.received_at = row.get<domain::Timestamp>(c);
    return f;
}

}  // namespace

std::vector<domain::Room> EnvironmentRepository::list_rooms() {
    auto conn = pool_.acquire();
    std::vector<domain::Room> out;
    for (auto row : conn->exec(kSelectRooms)) {
        out.push_back({row.get<int>(0), row.get<std::string>(1), row.get<std::string>(2),
                       row.get<double>(3), row.get<double>(4), row.get<double>(5),
                       row.get<double>(6)});
    }
    return out;
}

std::vector<domain::DoorState> EnvironmentRepository::list_doors() {
    auto conn = pool_.acquire();
    std::vector<domain::DoorState> out;
    for (auto row : conn->exec(kSelectDoors)) out.push_back(detail::door_state_from_row(row));
    return out;
}

std::vector<domain::StationState> EnvironmentRepository::list_stations() {
    auto conn = pool_.acquire();
    std::vector<domain::StationState> out;
    for (auto row : conn->exec(kSelectStations)) out.push_back(detail::station_state_from_row(row));
    return out;
}

std::vector<RobotRecord> EnvironmentRepository::list_robots() {
    auto conn = pool_.acquire();
    std::vector<RobotRecord> out;
    for (auto row : conn->exec(kSelectRobots)) {
        RobotRecord r;
        r.id = row.get<std::string>(0);
        r.battery_pct = row.get<std::optional<double>>(1);
        if (!row.is_null(2) && !row.is_null(3)) {
            r.pose = domain::Pose2{row.get<double>(2), row.get<double>(3),
                                   row.get<std::optional<double>>(4).value_or(0.0)};
        }
        r.connected = row.get<bool>(5);
        r.last_seen = row.get<std::optional<domain::Timestamp>>(6);
        if (!row.is_null(7)) r.factsheet = factsheet_from_row(row, 8);
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<domain::OpenPossibility> EnvironmentRepository::list_open_possibilities(
    const OpenPossibilityFilter& filter) {
    auto conn = pool_.acquire();
    std::vector<domain::OpenPossibility> out;
    for (auto row : conn->exec(kSelectPossibilities, filter.door_id, filter.iso_weekday)) {
        out.push_back({row.get<int>(0), row.get<int>(1), row.get<std::chrono::seconds>(2),
                       row.get<std::chrono::seconds>(3), row.get<double>(4), row.get<double>(5),
                       static_cast<long>(row.get<std::int64_t>(6)),
                       static_cast<long>(row.get<std::int64_t>(7))});
    }
    return out;
}

absl::Status EnvironmentRepository::update_station_state(
    domain::StationId id, domain::StationStatus status, const std::optional<domain::RobotId>& robot,
    double battery_level_pct, domain::Seconds remaining, domain::Timestamp now) {
    return run_transaction(pool_, [&](Transaction& tx) -> absl::Status {
        if (tx.exec(kUpdateStation, id, domain::to_string(status), robot, battery_level_pct,
                    remaining.count(), now)
                .affected() == 0) {
            return absl::NotFoundError("charging station " + std::to_string(id) + " not found");
        }
        return absl::OkStatus();
    });
}

absl::StatusOr<long> EnvironmentRepository::update_heartbeats(std::span<const Heartbeat> beats,
                                                             domain::Timestamp now) {
    if (beats.empty()) return 0L;
    std::vector<std::string> ids;
    std::vector<double> battery, x, y, yaw;
    for (const auto& b : beats) {
        ids.push_back(b.id);
        battery.push_back(b.battery_pct);
        x.push_back(b.pose.x_m);
        y.push_back(b.pose.y_m);
        yaw.push_back(b.pose.yaw_rad);
    }
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<long> {
        tx.exec(kAsyncCommit);  // rewritten about every second
        return tx.exec(kUpdateHeartbeats, ids, battery, x, y, yaw, now).affected();
    });
}

absl::Status EnvironmentRepository::upsert_robot(const domain::RobotId& id, double battery_pct,
                                                 const domain::Pose2& pose, bool connected,
                                                 domain::Timestamp now) {
    return run_transaction(pool_, [&](Transaction& tx) -> absl::Status {
        tx.exec(kAsyncCommit);  // presence is rewritten every few seconds
        tx.exec(kUpsertRobot, id, battery_pct, pose.x_m, pose.y_m, pose.yaw_rad, connected, now);
        return absl::OkStatus();
    });
}

absl::Status EnvironmentRepository::set_robot_factsheet(const domain::RobotId& id,
                                                        const domain::RobotFactsheet& f) {
    return run_transaction(pool_, [&](Transaction& tx) -> absl::Status {
        if (tx.exec(kUpsertRobotFactsheet, id, f.protocol, f.protocol_version, f.manufacturer,
                    f.serial_number, f.series_name, f.series_description, f.agv_kinematic,
                    f.agv_class, f.max_speed_mps, f.max_load_kg, f.localization_types,
                    f.navigation_types, f.supported_actions, f.received_at)
                .affected() == 0) {
            return absl::NotFoundError("robot '" + id + "' not found");
        }
        return absl::OkStatus();
    });
}

absl::Status EnvironmentRepository::set_robot_connected(const domain::RobotId& id, bool connected,
                                                        domain::Timestamp now) {
    return run_transaction(pool_, [&](Transaction& tx) -> absl::Status {
        if (tx.exec(kSetRobotConnected, id, connected, now).affected() == 0) {
            return absl::NotFoundError("robot '" + id + "' not found");
        }
        return absl::OkStatus();
    });
}

long EnvironmentRepository::mark_stale_robots_disconnected(domain::Timestamp seen_before) {
    auto conn = pool_.acquire();
    return static_cast<long>(conn->exec(kMarkStaleRobotsDisconnected, seen_before).affected());
}

}  // namespace roomwise::db
