#pragma once

#include <optional>
#include <string>
#include <vector>

#include "domain/geometry.hpp"
#include "common/occupancy_grid.hpp"

namespace roomwise::common {

/// A room: an axis-aligned box and a kind ("office", "meeting", ...).
struct Room {
    int id = 0;
    std::string name;
    std::string kind;
    double x_min_m = 0, x_max_m = 0, y_min_m = 0, y_max_m = 0;
    [[nodiscard]] bool contains(domain::Point2 p) const {
        return p.x_m >= x_min_m && p.x_m <= x_max_m && p.y_m >= y_min_m && p.y_m <= y_max_m;
    }
};

/// A door and the room it leads into; `position` is the sensing point in front of it.
struct Door {
    int id = 0;
    std::string name;
    domain::Point2 position;
    int room_id = 0;
};

struct Station {
    int id = 0;
    std::string name;
    domain::Point2 position;
};

/// What agent and simulator know of the building (EnvironmentService.GetBuilding).
struct Building {
    std::string name;
    OccupancyGrid grid;
    std::vector<Room> rooms;
    std::vector<Door> doors;
    std::vector<Station> stations;

    /// The room containing `p`, or nullptr for the corridor.
    [[nodiscard]] const Room* room_at(domain::Point2 p) const {
        for (const auto& r : rooms) {
            if (r.contains(p)) return &r;
        }
        return nullptr;
    }
    [[nodiscard]] const Room* room(int id) const {
        for (const auto& r : rooms) {
            if (r.id == id) return &r;
        }
        return nullptr;
    }
};

/// Up to `count` corridor points (free, outside every room, `clearance_m` from walls and
/// `spacing_m` apart, away from stations), ordered along the corridor; used as default robot
/// start poses. Deterministic.
[[nodiscard]] std::vector<domain::Point2> corridor_points(const Building& b, std::size_t count,
                                                 double clearance_m, double spacing_m);

}  // namespace roomwise::common
