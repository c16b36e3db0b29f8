#pragma once

#include <grpcpp/support/status.h>

#include "absl/status/status.h"
#include "domain/building.hpp"
#include "domain/fleet_state.hpp"
#include "domain/open_possibility.hpp"
#include "domain/task.hpp"
#include "domain/weights.hpp"
#include "google/protobuf/timestamp.pb.h"
#include "roomwise/v1/environment.pb.h"
#include "roomwise/v1/tasks.pb.h"
#include "roomwise/v1/weights.pb.h"
#include "services/plan_board.hpp"

/// Translation between the roomwise.v1 wire types and the domain, in one place.
namespace roomwise::api {

[[nodiscard]] grpc::Status to_grpc(const absl::Status& s);

void to_proto(domain::Timestamp t, google::protobuf::Timestamp* out);
[[nodiscard]] domain::Timestamp from_proto(const google::protobuf::Timestamp& t);
[[nodiscard]] inline bool is_set(const google::protobuf::Timestamp& t) {
    return t.seconds() != 0 || t.nanos() != 0;
}

[[nodiscard]] v1::TaskType to_proto(domain::TaskType t);
[[nodiscard]] std::optional<domain::TaskType> from_proto(v1::TaskType t);
[[nodiscard]] v1::TaskStatus to_proto(domain::TaskStatus s);
[[nodiscard]] std::optional<domain::TaskStatus> from_proto(v1::TaskStatus s);
[[nodiscard]] v1::StationStatus to_proto(domain::StationStatus s);
[[nodiscard]] std::optional<domain::StationStatus> from_proto(v1::StationStatus s);

void to_proto(const domain::Task& t, v1::Task* out);
void to_proto(const services::PostedPlan& p, v1::DispatchPlan* out);
/// The task with its latest dispatch plan from `plans` while it is pending (null: no board).
void to_proto(const domain::Task& t, const services::PlanBoard* plans, v1::Task* out);
void to_proto(const domain::Room& r, v1::Room* out);
void to_proto(const domain::DoorState& d, v1::Door* out);
void to_proto(const domain::StationState& s, v1::ChargingStation* out);
void to_proto(const domain::OpenPossibility& p, v1::OpenPossibility* out);

void to_proto(const domain::CostModel& m, v1::Weights* out);
[[nodiscard]] domain::CostModel from_proto(const v1::Weights& w);

}  // namespace roomwise::api
