#pragma once

#include <optional>
#include <string>
#include <vector>

#include "domain/geometry.hpp"

namespace roomwise::domain {

using RoomId = int;
using DoorId = int;
using StationId = int;

/// A room as the thesis's "room range": an axis-aligned rectangle, limits inclusive, metres.
struct Room {
    RoomId id = 0;
    std::string name;
    std::string kind;  ///< free text from the building file, e.g. "office", "meeting", "storage"
    double x_min_m = 0.0;
    double x_max_m = 0.0;
    double y_min_m = 0.0;
    double y_max_m = 0.0;

    [[nodiscard]] bool contains(Point2 p) const {
        return p.x_m >= x_min_m && p.x_m <= x_max_m && p.y_m >= y_min_m && p.y_m <= y_max_m;
    }
};

/// A door between the corridor and one room. `position` is where a robot stands to sense it
/// (the thesis: "in front of a door ... without entering").
struct Door {
    DoorId id = 0;
    std::string name;
    Point2 position;
    RoomId room_id = 0;
    double init_open_possibility = 0.5;  ///< prior for every weekday/hour slot, 0..1
};

struct ChargingStation {
    StationId id = 0;
    std::string name;
    Point2 position;
};

/// The semantic layer of a building (rooms, doors, stations). The occupancy grid is a
/// domain::OccupancyGrid; the two together are a domain::BuildingMap (building_map.hpp).
struct Building {
    std::string name;
    std::vector<Room> rooms;
    std::vector<Door> doors;
    std::vector<ChargingStation> stations;

    /// The room whose range contains `p`, or nullopt for the corridor.
    [[nodiscard]] std::optional<RoomId> room_at(Point2 p) const {
        for (const auto& r : rooms) {
            if (r.contains(p)) return r.id;
        }
        return std::nullopt;
    }
    [[nodiscard]] const Room* room(RoomId id) const {
        for (const auto& r : rooms) {
            if (r.id == id) return &r;
        }
        return nullptr;
    }
    [[nodiscard]] const Door* door_of_room(RoomId room) const {
        for (const auto& d : doors) {
            if (d.room_id == room) return &d;
        }
        return nullptr;
    }
    [[nodiscard]] const Door* door(DoorId id) const {
        for (const auto& d : doors) {
            if (d.id == id) return &d;
        }
        return nullptr;
    }
    [[nodiscard]] const ChargingStation* station(StationId id) const {
        for (const auto& s : stations) {
            if (s.id == id) return &s;
        }
        return nullptr;
    }

    /// Doors a trip from `from` to `to` passes: the start room's door when leaving it, then the
    /// goal room's door when entering it. A trip inside one room passes none.
    [[nodiscard]] std::vector<DoorId> doors_between(Point2 from, Point2 to) const {
        std::vector<DoorId> out;
        auto a = room_at(from);
        auto b = room_at(to);
        if (a == b) return out;
        if (a) {
            if (const auto* d = door_of_room(*a)) out.push_back(d->id);
        }
        if (b) {
            if (const auto* d = door_of_room(*b)) out.push_back(d->id);
        }
        return out;
    }
};

}  // namespace roomwise::domain
