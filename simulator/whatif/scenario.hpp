#pragma once

#include <vector>

#include "absl/status/status.h"
#include "domain/building.hpp"

namespace roomwise::whatif {

/// "What happens if" changes to a building before a what-if run (roomwise-whatif
/// --remove-stations): the server, its allocator and the simulated stations all read the
/// building, so a station removed here exists for none of them.
/// INVALID_ARGUMENT for an id the building has no station with, an id given twice, or
/// removing every station (robots could not charge at all).
[[nodiscard]] absl::Status remove_stations(domain::Building& building, const std::vector<int>& ids);

}  // namespace roomwise::whatif
