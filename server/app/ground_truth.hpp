#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "domain/open_possibility.hpp"

namespace roomwise::app {

/// One line of the simulator's ground-truth CSV (roomwise-sim --truth-out).
struct GroundTruthRow {
    int door_id = 0;
    int room_id = 0;
    std::string room_kind;
    int iso_weekday = 1;
    int hour = 0;
    double open_probability = 0.0;
};

/// Reads the CSV (door_id,room_id,room_kind,weekday,hour,open_probability; a header line is
/// skipped). Errors name the file and the line.
absl::StatusOr<std::vector<GroundTruthRow>> read_ground_truth(const std::string& path);

/// The rows as one-hour open-possibility rows whose prior is the truth (the oracle's table).
std::vector<domain::OpenPossibility> as_open_possibilities(const std::vector<GroundTruthRow>& rows);

}  // namespace roomwise::app
