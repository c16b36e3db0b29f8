#pragma once

#include "domain/building.hpp"
#include "domain/occupancy_grid.hpp"

namespace roomwise::domain {

/// A building as every process knows it: the semantic layer (rooms, doors, stations) and the
/// occupancy grid in the same map frame. The server's world::World extends it with the robot
/// parameters of the building file; agent, simulator and bridge get it from GetBuilding
/// (common::from_proto).
struct BuildingMap {
    Building building;
    OccupancyGrid grid;
};

}  // namespace roomwise::domain
