#pragma once

#include <filesystem>

#include "absl/status/statusor.h"
#include "domain/occupancy_grid.hpp"

namespace roomwise::world {

/// Loads a ROS map_server map: the YAML (image, resolution, origin, occupied_thresh, free_thresh,
/// negate, optional mode: trinary) and the PGM it names, relative to the YAML's folder.
/// Trinary semantics: p = (max - v) / max (v / max when negate); occupied if p > occupied_thresh,
/// free if p < free_thresh, unknown otherwise. Image row 0 is the map's top (max y).
[[nodiscard]] absl::StatusOr<domain::OccupancyGrid> load_occupancy_grid(
    const std::filesystem::path& map_yaml);

}  // namespace roomwise::world
