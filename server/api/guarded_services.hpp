#pragma once

#include "api/request_guard.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "roomwise/v1/tasks.grpc.pb.h"
#include "roomwise/v1/weights.grpc.pb.h"

namespace roomwise::api {

// The services the server registers: each method asks the RequestGuard first (token or robot
// certificate, role, rate; docs/security.md) and only then calls the real service. gRPC C++
// server interceptors cannot refuse a call, and an AuthMetadataProcessor neither runs on
// insecure ports nor on the gateway's in-process channel; these wrappers run on every
// transport. A method missing here is answered UNIMPLEMENTED by the generated base class:
// nothing is reachable unguarded.

class GuardedTaskService final : public v1::TaskService::Service {
public:
    GuardedTaskService(v1::TaskService::Service& inner, const RequestGuard& guard)
        : inner_(inner), guard_(guard) {}
    grpc::Status SubmitTask(grpc::ServerContext*, const v1::SubmitTaskRequest*, v1::Task*) override;
    grpc::Status SubmitChain(grpc::ServerContext*, const v1::SubmitChainRequest*,
                             v1::SubmitChainResponse*) override;
    grpc::Status GetTask(grpc::ServerContext*, const v1::GetTaskRequest*, v1::Task*) override;
    grpc::Status ListTasks(grpc::ServerContext*, const v1::ListTasksRequest*,
                           v1::ListTasksResponse*) override;
    grpc::Status CancelTask(grpc::ServerContext*, const v1::CancelTaskRequest*, v1::Task*) override;

private:
    v1::TaskService::Service& inner_;
    const RequestGuard& guard_;
};

class GuardedEnvironmentService final : public v1::EnvironmentService::Service {
public:
    GuardedEnvironmentService(v1::EnvironmentService::Service& inner, const RequestGuard& guard)
        : inner_(inner), guard_(guard) {}
    grpc::Status ListRooms(grpc::ServerContext*, const v1::ListRoomsRequest*,
                           v1::ListRoomsResponse*) override;
    grpc::Status ListDoors(grpc::ServerContext*, const v1::ListDoorsRequest*,
                           v1::ListDoorsResponse*) override;
    grpc::Status ListOpenPossibilities(grpc::ServerContext*,
                                       const v1::ListOpenPossibilitiesRequest*,
                                       v1::ListOpenPossibilitiesResponse*) override;
    grpc::Status ListDoorPredictions(grpc::ServerContext*, const v1::ListDoorPredictionsRequest*,
                                     v1::ListDoorPredictionsResponse*) override;
    grpc::Status ListMeasurements(grpc::ServerContext*, const v1::ListMeasurementsRequest*,
                                  v1::ListMeasurementsResponse*) override;
    grpc::Status ImportMeasurements(grpc::ServerContext*, const v1::ImportMeasurementsRequest*,
                                    v1::ImportMeasurementsResponse*) override;
    grpc::Status ReportDoorStates(grpc::ServerContext*, const v1::ReportDoorStatesRequest*,
                                  v1::ReportDoorStatesResponse*) override;
    grpc::Status ListChargingStations(grpc::ServerContext*, const v1::ListChargingStationsRequest*,
                                      v1::ListChargingStationsResponse*) override;
    grpc::Status UpdateChargingStation(grpc::ServerContext*,
                                       const v1::UpdateChargingStationRequest*,
                                       v1::ChargingStation*) override;
    grpc::Status ListRobots(grpc::ServerContext*, const v1::ListRobotsRequest*,
                            v1::ListRobotsResponse*) override;
    grpc::Status GetClock(grpc::ServerContext*, const v1::GetClockRequest*,
                          v1::ClockInfo*) override;
    grpc::Status GetBuilding(grpc::ServerContext*, const v1::GetBuildingRequest*,
                             v1::Building*) override;

private:
    v1::EnvironmentService::Service& inner_;
    const RequestGuard& guard_;
};

class GuardedWeightsService final : public v1::WeightsService::Service {
public:
    GuardedWeightsService(v1::WeightsService::Service& inner, const RequestGuard& guard)
        : inner_(inner), guard_(guard) {}
    grpc::Status GetWeights(grpc::ServerContext*, const v1::GetWeightsRequest*,
                            v1::Weights*) override;
    grpc::Status UpdateWeights(grpc::ServerContext*, const v1::UpdateWeightsRequest*,
                               v1::Weights*) override;

private:
    v1::WeightsService::Service& inner_;
    const RequestGuard& guard_;
};

/// RobotLink: the stream is checked when it opens; the robot id of each Hello is checked by
/// RobotLinkService through its Options::check_robot_id (wired to RequestGuard::check_robot_id).
class GuardedRobotLink final : public v1::RobotLink::Service {
public:
    GuardedRobotLink(v1::RobotLink::Service& inner, const RequestGuard& guard)
        : inner_(inner), guard_(guard) {}
    grpc::Status Connect(
        grpc::ServerContext* ctx,
        grpc::ServerReaderWriter<v1::ServerMessage, v1::RobotMessage>* stream) override;

private:
    v1::RobotLink::Service& inner_;
    const RequestGuard& guard_;
};

}  // namespace roomwise::api
