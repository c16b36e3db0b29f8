#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "domain/open_possibility.hpp"

namespace roomwise::app {

/// Reads the simulator's ground-truth CSV (roomwise-sim --truth-out: door_id, room_id, room_kind,
/// weekday, hour, open_probability) as one-hour open-possibility rows whose prior is the truth.
/// Errors name the file and the line.
absl::StatusOr<std::vector<domain::OpenPossibility>> read_ground_truth(const std::string& path);

}  // namespace roomwise::app
