#pragma once

#include <vector>

#include "domain/open_possibility.hpp"
#include "common/building.hpp"
#include "simulator/ground_truth.hpp"
#include "world/world.hpp"

namespace roomwise::whatif {

/// The building as robots and simulator get it from GetBuilding (grid values 0 free, 100
/// occupied, -1 unknown; rooms, doors, stations), made from the server's world directly instead
/// of over the wire.
[[nodiscard]] common::Building building_view(const world::World& world);

/// The oracle's table rows: the truth as one-hour slots whose prior is the truth, as the
/// server loads the truth file under --oracle (app::as_open_possibilities).
[[nodiscard]] std::vector<domain::OpenPossibility> oracle_rows(const std::vector<sim::TruthRow>& truth);

}  // namespace roomwise::whatif
