#pragma once

// Translation between the roomwise.v1 contract and the plain types of agent and simulator.

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "domain/building_map.hpp"
#include "domain/time.hpp"
#include "domain/clock.hpp"
#include "google/protobuf/timestamp.pb.h"
#include "roomwise/v1/common.pb.h"
#include "roomwise/v1/environment.pb.h"
#include "roomwise/v1/robot_link.pb.h"

namespace roomwise::common {

[[nodiscard]] domain::Timestamp from_proto(const google::protobuf::Timestamp& t);
[[nodiscard]] google::protobuf::Timestamp to_proto(domain::Timestamp t);
[[nodiscard]] domain::Pose2 from_proto(const roomwise::v1::Pose& p);
[[nodiscard]] roomwise::v1::Pose to_proto(const domain::Pose2& p);
[[nodiscard]] domain::Point2 from_proto(const roomwise::v1::Point& p);
[[nodiscard]] roomwise::v1::Point to_proto(domain::Point2 p);

/// The building of GetBuilding; fails on an undecodable occupancy grid. The message's grid rows
/// run from the top (max y), the domain grid's from the bottom: flipped here.
[[nodiscard]] absl::StatusOr<domain::BuildingMap> from_proto(const roomwise::v1::Building& b);

/// The measurement ids an Ack settles, which the sender may forget: the stored ones and the
/// ones refused for good (`rejected_measurements`: resending them changes nothing).
[[nodiscard]] std::vector<uint64_t> settled_measurement_ids(const roomwise::v1::Ack& ack);

/// Apply ClockInfo to `clock` (re-anchors it, waking its sleepers); a zero or negative speed is
/// taken as 1, a missing epoch as now.
void apply_clock_info(const roomwise::v1::ClockInfo& info, domain::ScaledClock& clock);

}  // namespace roomwise::common
