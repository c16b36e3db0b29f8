#pragma once

#include <array>
#include <map>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "domain/time.hpp"

namespace roomwise::sim {

/// Open probability per ISO weekday (index 0 = Monday) and UTC hour.
struct OpenProfile {
    std::array<std::array<double, 24>, 7> p{};
    [[nodiscard]] double at(domain::WeekHour t) const {
        return p[static_cast<std::size_t>(t.iso_weekday - 1)][static_cast<std::size_t>(t.hour)];
    }
};

/// The ground-truth door occupancy schedule (simulator/worlds/office/door_schedule.yaml, format
/// in docs/simulator.md): profiles keyed by room kind, a default profile for other kinds,
/// optional per-door overrides, and how long a sampled door state persists.
class DoorSchedule {
public:
    /// Parse the YAML text; errors say which entry and value is wrong.
    [[nodiscard]] static absl::StatusOr<DoorSchedule> parse(std::string_view yaml_text);

    /// The profile of `door_id` in a room of kind `room_kind`: the door's override, else the
    /// kind's profile, else the default profile.
    [[nodiscard]] const OpenProfile& profile_for(int door_id, const std::string& room_kind) const;
    [[nodiscard]] double open_probability(int door_id, const std::string& room_kind,
                                          domain::Timestamp at) const {
        return profile_for(door_id, room_kind).at(domain::week_hour_of(at));
    }
    /// A sampled door state holds for a uniform duration in [min, max] (simulated).
    [[nodiscard]] domain::Seconds dwell_min() const { return dwell_min_; }
    [[nodiscard]] domain::Seconds dwell_max() const { return dwell_max_; }

private:
    std::map<std::string, OpenProfile> profiles_;
    std::map<int, OpenProfile> doors_;
    OpenProfile default_;
    domain::Seconds dwell_min_{120.0};
    domain::Seconds dwell_max_{600.0};
};

}  // namespace roomwise::sim
