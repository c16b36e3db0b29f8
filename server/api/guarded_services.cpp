#include "api/guarded_services.hpp"

namespace roomwise::api {

// Each method: the guard with the method's full name (the key of security::access_rules()),
// then the real service.

grpc::Status GuardedTaskService::SubmitTask(grpc::ServerContext* ctx,
                                            const v1::SubmitTaskRequest* req, v1::Task* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.TaskService/SubmitTask"); !st.ok()) return st;
    return inner_.SubmitTask(ctx, req, resp);
}

grpc::Status GuardedTaskService::SubmitChain(grpc::ServerContext* ctx,
                                             const v1::SubmitChainRequest* req,
                                             v1::SubmitChainResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.TaskService/SubmitChain"); !st.ok()) return st;
    return inner_.SubmitChain(ctx, req, resp);
}

grpc::Status GuardedTaskService::GetTask(grpc::ServerContext* ctx, const v1::GetTaskRequest* req,
                                         v1::Task* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.TaskService/GetTask"); !st.ok()) return st;
    return inner_.GetTask(ctx, req, resp);
}

grpc::Status GuardedTaskService::ListTasks(grpc::ServerContext* ctx,
                                           const v1::ListTasksRequest* req,
                                           v1::ListTasksResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.TaskService/ListTasks"); !st.ok()) return st;
    return inner_.ListTasks(ctx, req, resp);
}

grpc::Status GuardedTaskService::CancelTask(grpc::ServerContext* ctx,
                                            const v1::CancelTaskRequest* req, v1::Task* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.TaskService/CancelTask"); !st.ok()) return st;
    return inner_.CancelTask(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::ListRooms(grpc::ServerContext* ctx,
                                                  const v1::ListRoomsRequest* req,
                                                  v1::ListRoomsResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/ListRooms"); !st.ok())
        return st;
    return inner_.ListRooms(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::ListDoors(grpc::ServerContext* ctx,
                                                  const v1::ListDoorsRequest* req,
                                                  v1::ListDoorsResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/ListDoors"); !st.ok())
        return st;
    return inner_.ListDoors(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::ListOpenPossibilities(
    grpc::ServerContext* ctx, const v1::ListOpenPossibilitiesRequest* req,
    v1::ListOpenPossibilitiesResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/ListOpenPossibilities");
        !st.ok())
        return st;
    return inner_.ListOpenPossibilities(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::ListDoorPredictions(
    grpc::ServerContext* ctx, const v1::ListDoorPredictionsRequest* req,
    v1::ListDoorPredictionsResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/ListDoorPredictions");
        !st.ok())
        return st;
    return inner_.ListDoorPredictions(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::ListMeasurements(grpc::ServerContext* ctx,
                                                         const v1::ListMeasurementsRequest* req,
                                                         v1::ListMeasurementsResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/ListMeasurements"); !st.ok())
        return st;
    return inner_.ListMeasurements(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::ImportMeasurements(grpc::ServerContext* ctx,
                                                           const v1::ImportMeasurementsRequest* req,
                                                           v1::ImportMeasurementsResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/ImportMeasurements");
        !st.ok())
        return st;
    return inner_.ImportMeasurements(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::ReportDoorStates(grpc::ServerContext* ctx,
                                                         const v1::ReportDoorStatesRequest* req,
                                                         v1::ReportDoorStatesResponse* resp) {
    if (auto st = guard_.check(*ctx, security::method::kReportDoorStates); !st.ok()) return st;
    if (auto st = guard_.check_sensor(*ctx, req->sensor()); !st.ok()) return st;
    return inner_.ReportDoorStates(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::ListChargingStations(
    grpc::ServerContext* ctx, const v1::ListChargingStationsRequest* req,
    v1::ListChargingStationsResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/ListChargingStations");
        !st.ok())
        return st;
    return inner_.ListChargingStations(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::UpdateChargingStation(
    grpc::ServerContext* ctx, const v1::UpdateChargingStationRequest* req,
    v1::ChargingStation* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/UpdateChargingStation");
        !st.ok())
        return st;
    return inner_.UpdateChargingStation(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::ListRobots(grpc::ServerContext* ctx,
                                                   const v1::ListRobotsRequest* req,
                                                   v1::ListRobotsResponse* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/ListRobots"); !st.ok())
        return st;
    return inner_.ListRobots(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::GetClock(grpc::ServerContext* ctx,
                                                 const v1::GetClockRequest* req,
                                                 v1::ClockInfo* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/GetClock"); !st.ok())
        return st;
    return inner_.GetClock(ctx, req, resp);
}

grpc::Status GuardedEnvironmentService::GetBuilding(grpc::ServerContext* ctx,
                                                    const v1::GetBuildingRequest* req,
                                                    v1::Building* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.EnvironmentService/GetBuilding"); !st.ok())
        return st;
    return inner_.GetBuilding(ctx, req, resp);
}

grpc::Status GuardedWeightsService::GetWeights(grpc::ServerContext* ctx,
                                               const v1::GetWeightsRequest* req,
                                               v1::Weights* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.WeightsService/GetWeights"); !st.ok()) return st;
    return inner_.GetWeights(ctx, req, resp);
}

grpc::Status GuardedWeightsService::UpdateWeights(grpc::ServerContext* ctx,
                                                  const v1::UpdateWeightsRequest* req,
                                                  v1::Weights* resp) {
    if (auto st = guard_.check(*ctx, "/roomwise.v1.WeightsService/UpdateWeights"); !st.ok())
        return st;
    return inner_.UpdateWeights(ctx, req, resp);
}

grpc::Status GuardedRobotLink::Connect(
    grpc::ServerContext* ctx,
    grpc::ServerReaderWriter<v1::ServerMessage, v1::RobotMessage>* stream) {
    if (auto st = guard_.check(*ctx, security::method::kRobotLinkConnect); !st.ok()) return st;
    return inner_.Connect(ctx, stream);
}

}  // namespace roomwise::api
