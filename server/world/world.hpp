#pragma once

#include <filesystem>
#include <optional>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "domain/building.hpp"
#include "domain/building_map.hpp"
#include "domain/geometry.hpp"
#include "domain/occupancy_grid.hpp"

namespace roomwise::world {

/// How far (metres) a door's sensing point may be from its room's rectangle.
inline constexpr double kMaxDoorDistanceM = 1.0;

/// Robot parameters a building file may carry.
struct RobotParameters {
    std::optional<double> radius_m;  ///< footprint radius, metres
};

/// A building file loaded: the building map (its semantic layer and occupancy grid, validated
/// against each other) and the robot parameters the file may carry.
struct World : domain::BuildingMap {
    RobotParameters robot;

    /// Whether a robot may be sent to `p` as far as the map alone tells: on the map and in a free
    /// cell. INVALID_ARGUMENT naming the point otherwise. Reachability is the planner's.
    [[nodiscard]] absl::Status validate_target(domain::Point2 p) const;
    /// State of the cell at `p`; nullopt off the map.
    [[nodiscard]] std::optional<domain::CellState> cell_state(domain::Point2 p) const {
        return grid.state_at(p);
    }
    [[nodiscard]] const domain::Room* room(domain::RoomId id) const { return building.room(id); }
};

/// Loads a building file (docs/building-format.md) and the map it names (relative to the
/// building file's folder), and validates them together: ids unique, rooms on the map and not
/// overlapping, each door within kMaxDoorDistanceM of its room, outside every room and in a free
/// cell, each station in a free cell. Errors name the file, the field and the value.
[[nodiscard]] absl::StatusOr<World> load_world(const std::filesystem::path& building_yaml);

}  // namespace roomwise::world
