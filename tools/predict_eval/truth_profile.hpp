#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "predict_eval/door_trace.hpp"

namespace roomwise::tools {

/// The simulator's ground truth (roomwise-sim --truth-out): open probability per door, ISO
/// weekday and UTC hour, with the door's room kind.
struct TruthProfile {
    struct Door {
        domain::DoorId id = 0;
        std::string room_kind;
        std::array<std::array<double, 24>, 7> p{};  ///< [iso weekday - 1][hour]
    };
    std::vector<Door> doors;

    /// Parses `door_id,room_id,room_kind,weekday,hour,open_probability` (header skipped).
    [[nodiscard]] static absl::StatusOr<TruthProfile> parse(const std::string& text,
                                                            const std::string& source);

    /// Door traces drawn the way roomwise-sim draws door states: a state holds for a uniform
    /// dwell in [dwell_min_s, dwell_max_s], then is redrawn open with the truth's probability at
    /// that moment; recorded once a minute (at the minute's 59th second) for `days` days from
    /// `start`. Seeded per door.
    [[nodiscard]] std::vector<DoorTrace> simulate(domain::Timestamp start, int days,
                                                  double dwell_min_s, double dwell_max_s,
                                                  std::uint64_t seed) const;
};

}  // namespace roomwise::tools
