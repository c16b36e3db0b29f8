#pragma once

// Internal to roomwise_db: column lists and row -> domain conversions shared by repositories.

#include <stdexcept>

#include "db/result.hpp"
#include "domain/fleet_state.hpp"
#include "domain/task.hpp"

namespace roomwise::db::detail {

// Adjacent string literals, so statements stay compile-time constants.
#define ROOMWISE_TASK_COLUMNS                                                                  \
    "id, type, status, priority, target_id, target_x_m, target_y_m, target_room_id, robot_id," \
    " dependency, description, attempts, last_error, created_at, earliest_start, start_time,"  \
    " finish_time, attempt_token, distance_m, energy_pct, drive_seconds, deadline"
#define ROOMWISE_DOOR_STATE_COLUMNS \
    "id, name, x_m, y_m, room_id, init_open_possibility, status, last_update, is_used"
#define ROOMWISE_STATION_STATE_COLUMNS \
    "id, name, x_m, y_m, status, robot_id, battery_level_pct, remaining_s"

inline domain::Task task_from_row(const Row& row) {
    domain::Task t;
    t.id = row.get<std::int64_t>(0);
    const auto type = domain::task_type_from_string(row.text(1));
    const auto status = domain::task_status_from_string(row.text(2));
    if (!type || !status) throw std::logic_error("tasks row with unknown type or status");
    t.type = *type;
    t.status = *status;
    t.priority = row.get<int>(3);
    t.target_id = row.get<std::int64_t>(4);
    t.target = {row.get<double>(5), row.get<double>(6)};
    t.target_room = row.get<std::optional<int>>(7);
    t.robot_id = row.get<std::optional<std::string>>(8);
    t.dependency = row.get<std::optional<std::int64_t>>(9);
    t.description = row.get<std::string>(10);
    t.attempts = row.get<int>(11);
    t.last_error = row.get<std::string>(12);
    t.created_at = row.get<domain::Timestamp>(13);
    t.earliest_start = row.get<std::optional<domain::Timestamp>>(14);
    t.start_time = row.get<std::optional<domain::Timestamp>>(15);
    t.finish_time = row.get<std::optional<domain::Timestamp>>(16);
    t.attempt_token = row.get<std::int64_t>(17);
    if (const auto distance = row.get<std::optional<double>>(18)) {
        t.odometry = domain::TaskOdometry{*distance, row.get<std::optional<double>>(19).value_or(0.0),
                                          row.get<std::optional<double>>(20).value_or(0.0)};
    }
    t.deadline = row.get<std::optional<domain::Timestamp>>(21);
    return t;
}

inline domain::DoorState door_state_from_row(const Row& row) {
    domain::DoorState d;
    d.door.id = row.get<int>(0);
    d.door.name = row.get<std::string>(1);
    d.door.position = {row.get<double>(2), row.get<double>(3)};
    d.door.room_id = row.get<int>(4);
    d.door.init_open_possibility = row.get<double>(5);
    d.open = row.get<std::optional<bool>>(6);
    d.last_update = row.get<std::optional<domain::Timestamp>>(7);
    d.is_used = row.get<bool>(8);
    return d;
}

inline domain::StationState station_state_from_row(const Row& row) {
    domain::StationState s;
    s.station.id = row.get<int>(0);
    s.station.name = row.get<std::string>(1);
    s.station.position = {row.get<double>(2), row.get<double>(3)};
    const auto status = domain::station_status_from_string(row.text(4));
    if (!status) throw std::logic_error("charging_stations row with unknown status");
    s.status = *status;
    s.robot_id = row.get<std::optional<std::string>>(5);
    s.battery_level_pct = row.get<double>(6);
    s.remaining = domain::Seconds{row.get<double>(7)};
    return s;
}

}  // namespace roomwise::db::detail
