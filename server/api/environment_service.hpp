#pragma once

#include <functional>

#include "domain/clock.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "services/door_prediction_source.hpp"
#include "services/fleet_events.hpp"
#include "services/ports/environment_store.hpp"
#include "services/ports/measurement_store.hpp"
#include "world/world.hpp"

namespace roomwise::api {

/// A robot as ListRobots (and the dashboard snapshot) shows it; battery 0 when never reported.
void to_proto(const services::RobotRecord& r, v1::Robot* out);

/// roomwise.v1.EnvironmentService: queries of the world model and of what has been learned,
/// and the charging-station nodes' state updates.
class EnvironmentServiceImpl final : public v1::EnvironmentService::Service {
public:
    EnvironmentServiceImpl(services::EnvironmentStore& env,
                           services::MeasurementStore& measurements, services::FleetEvents& events,
                           const world::World& world, const domain::Clock& clock,
                           std::function<v1::ClockInfo()> clock_info,
                           const services::DoorPredictionSource& predictions,
                           double observation_hold_s);

    grpc::Status ListRooms(grpc::ServerContext*, const v1::ListRoomsRequest*,
                           v1::ListRoomsResponse*) override;
    grpc::Status ListDoors(grpc::ServerContext*, const v1::ListDoorsRequest*,
                           v1::ListDoorsResponse*) override;
    grpc::Status ListOpenPossibilities(grpc::ServerContext*, const v1::ListOpenPossibilitiesRequest*,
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
    grpc::Status UpdateChargingStation(grpc::ServerContext*, const v1::UpdateChargingStationRequest*,
                                       v1::ChargingStation*) override;
    grpc::Status ListRobots(grpc::ServerContext*, const v1::ListRobotsRequest*,
                            v1::ListRobotsResponse*) override;
    grpc::Status GetClock(grpc::ServerContext*, const v1::GetClockRequest*, v1::ClockInfo*) override;
    grpc::Status GetBuilding(grpc::ServerContext*, const v1::GetBuildingRequest*,
                             v1::Building*) override;

private:
    services::EnvironmentStore& env_;
    services::MeasurementStore& measurements_;
    services::FleetEvents& events_;
    const world::World& world_;
    const domain::Clock& clock_;
    std::function<v1::ClockInfo()> clock_info_;
    const services::DoorPredictionSource& predictions_;
    /// A door's last measurement holds this long for next_likely_open, as in the allocator.
    double observation_hold_s_;
    v1::Building building_;  ///< static part, built once
};

}  // namespace roomwise::api
