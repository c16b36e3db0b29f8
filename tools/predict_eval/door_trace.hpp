#pragma once

#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "domain/building.hpp"
#include "domain/time.hpp"

namespace roomwise::tools {

/// One recorded door state: the door was `open` (or closed) from `at` until the next row.
struct TraceRow {
    domain::Timestamp at;
    bool open = false;
};

/// Recorded states of one door, sorted by time (a step function).
struct DoorTrace {
    domain::DoorId door = 0;
    std::string group;  ///< room kind, when the source knows it
    std::vector<TraceRow> rows;

    /// The state at `t`: the last row at or before `t`; nullopt before the first row.
    [[nodiscard]] std::optional<bool> state_at(domain::Timestamp t) const;
};

/// Parses a trace file: either lines `<unix seconds> <0|1>` (one door, given `door`), or CSV
/// lines `door_id,timestamp,open` (an optional header line starting with a letter is skipped),
/// where timestamp is unix seconds. `offset_s` is added to every timestamp (the FreMEn files
/// count from 0). Blank lines and lines starting with '#' are skipped. Errors name the file,
/// the line number and the text.
[[nodiscard]] absl::StatusOr<std::vector<DoorTrace>> parse_trace(const std::string& text,
                                                                 const std::string& source,
                                                                 domain::DoorId door,
                                                                 long offset_s);

}  // namespace roomwise::tools
