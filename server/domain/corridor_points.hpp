#pragma once

#include <cstddef>
#include <vector>

#include "domain/building_map.hpp"
#include "domain/geometry.hpp"

namespace roomwise::domain {

/// Up to `count` corridor points (free, outside every room, `clearance_m` from walls and
/// `spacing_m` apart, away from stations), ordered along the corridor; the default robot start
/// poses of agent and what-if engine. Deterministic.
[[nodiscard]] std::vector<Point2> corridor_points(const BuildingMap& map, std::size_t count,
                                                  double clearance_m, double spacing_m);

}  // namespace roomwise::domain
