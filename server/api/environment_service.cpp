#include "api/environment_service.hpp"

#include <algorithm>
#include <chrono>

#include "absl/strings/str_cat.h"
#include "api/convert.hpp"
#include "api/request_validation.hpp"
#include "api/robot_factsheet_convert.hpp"
#include "api/task_service.hpp"
#include "services/door_forecast.hpp"

namespace roomwise::api {
namespace {

int cell_value(domain::CellState s) {
    switch (s) {
        case domain::CellState::kFree: return 0;
        case domain::CellState::kOccupied: return 100;
        case domain::CellState::kUnknown: return -1;
    }
    return -1;
}

/// The readings of an import or a sensor report as the service's values; a reading whose time
/// is unreadable is answered in `response` as bad_time (and counted), the rest are returned.
template <typename Readings, typename Response>
std::vector<services::HistoryReading> readings_from_proto(const Readings& readings,
                                                          services::FleetEvents& events,
                                                          Response* response) {
    std::vector<services::HistoryReading> batch;
    batch.reserve(static_cast<std::size_t>(readings.size()));
    for (int i = 0; i < readings.size(); ++i) {
        const auto& r = readings.Get(i);
        if (auto st = validate_timestamp(r.measured_at(),
                                         absl::StrCat("readings[", i, "].measured_at"));
            !st.ok()) {
            auto* x = response->add_rejected();
            x->set_id(r.id());
            x->set_reason(std::string(services::to_string(services::MeasurementRejection::kBadTime)));
            x->set_message(std::string(st.message()));
            events.count_rejected(services::MeasurementRejection::kBadTime);
            continue;
        }
        batch.push_back({r.id(), r.door_id(), from_proto(r.measured_at()), r.open()});
    }
    return batch;
}

/// What the recorder did with the readings, into `response`.
template <typename Response>
void outcome_to_proto(const services::ImportOutcome& outcome, Response* response) {
    response->set_stored(static_cast<std::int32_t>(outcome.stored));
    response->set_duplicates(static_cast<std::int32_t>(outcome.duplicates));
    for (const auto& r : outcome.rejected) {
        auto* x = response->add_rejected();
        x->set_id(r.id);
        x->set_reason(std::string(services::to_string(r.reason)));
        x->set_message(r.message);
    }
}

constexpr int kDefaultPredictionHours = 24;
constexpr double kDefaultThreshold = 0.5;
constexpr int kDefaultHorizonHours = 12;

void forecast_to_proto(const services::DoorForecast& f, v1::DoorPrediction* out) {
    out->set_door_id(f.door);
    for (const auto& h : f.hours) {
        auto* o = out->add_hours();
        to_proto(h.start, o->mutable_start_time());
        to_proto(h.at, o->mutable_predicted_at());
        const auto wt = domain::week_time_of(h.start);
        o->set_weekday(wt.iso_weekday);
        o->set_hour(static_cast<int>(wt.time_of_day / std::chrono::hours(1)));
        o->set_p_open(h.p_open);
        o->set_uncertainty(h.uncertainty);
    }
    if (f.next_likely_open) to_proto(*f.next_likely_open, out->mutable_next_likely_open());
    out->set_description(f.description);
}

}  // namespace

EnvironmentServiceImpl::EnvironmentServiceImpl(services::EnvironmentStore& env,
                                               services::MeasurementStore& measurements,
                                               services::FleetEvents& events,
                                               const world::World& world,
                                               const domain::Clock& clock,
                                               std::function<v1::ClockInfo()> clock_info,
                                               const services::DoorPredictionSource& predictions,
                                               double observation_hold_s)
    : env_(env), measurements_(measurements), events_(events), world_(world), clock_(clock),
      clock_info_(std::move(clock_info)), predictions_(predictions),
      observation_hold_s_(observation_hold_s) {
    const auto& g = world_.grid;
    building_.set_name(world_.building.name);
    building_.set_origin_x(g.origin().x_m);
    building_.set_origin_y(g.origin().y_m);
    building_.set_resolution(g.resolution_m());
    building_.set_width(g.width());
    building_.set_height(g.height());
    // Run-length encoding, image order: row 0 is the top (max y), as in the PGM.
    int run_value = 2;
    int run_length = 0;
    for (int y = g.height() - 1; y >= 0; --y) {
        for (int x = 0; x < g.width(); ++x) {
            const int v = cell_value(g.at({x, y}));
            if (v == run_value) {
                ++run_length;
                continue;
            }
            if (run_length > 0) {
                building_.add_occupancy_rle(run_value);
                building_.add_occupancy_rle(run_length);
            }
            run_value = v;
            run_length = 1;
        }
    }
    if (run_length > 0) {
        building_.add_occupancy_rle(run_value);
        building_.add_occupancy_rle(run_length);
    }
    for (const auto& r : world_.building.rooms) to_proto(r, building_.add_rooms());
}

grpc::Status EnvironmentServiceImpl::ListRooms(grpc::ServerContext*, const v1::ListRoomsRequest*,
                                               v1::ListRoomsResponse* out) {
    return guarded("ListRooms", [&] {
        for (const auto& r : env_.list_rooms()) to_proto(r, out->add_rooms());
        return grpc::Status::OK;
    });
}

grpc::Status EnvironmentServiceImpl::ListDoors(grpc::ServerContext*, const v1::ListDoorsRequest*,
                                               v1::ListDoorsResponse* out) {
    return guarded("ListDoors", [&] {
        for (const auto& d : env_.list_doors()) to_proto(d, out->add_doors());
        return grpc::Status::OK;
    });
}

grpc::Status EnvironmentServiceImpl::ListOpenPossibilities(
    grpc::ServerContext*, const v1::ListOpenPossibilitiesRequest* req,
    v1::ListOpenPossibilitiesResponse* out) {
    return guarded("ListOpenPossibilities", [&] {
        if (auto st = validate(*req); !st.ok()) return to_grpc(st);
        services::OpenPossibilityFilter f;
        if (req->door_id() != 0) f.door_id = req->door_id();
        if (req->weekday() != 0) f.iso_weekday = req->weekday();
        for (const auto& p : env_.list_open_possibilities(f)) to_proto(p, out->add_possibilities());
        return grpc::Status::OK;
    });
}

grpc::Status EnvironmentServiceImpl::ListDoorPredictions(grpc::ServerContext*,
                                                         const v1::ListDoorPredictionsRequest* req,
                                                         v1::ListDoorPredictionsResponse* out) {
    return guarded("ListDoorPredictions", [&] {
        if (auto st = validate(*req); !st.ok()) return to_grpc(st);
        const auto now = clock_.now();
        auto doors = env_.list_doors();
        if (req->door_id() != 0) {
            std::erase_if(doors, [&](const domain::DoorState& d) { return d.door.id != req->door_id(); });
            if (doors.empty()) {
                return to_grpc(absl::NotFoundError(
                    absl::StrCat("door_id ", req->door_id(), " is no door of the building")));
            }
        }
        std::sort(doors.begin(), doors.end(),
                  [](const auto& a, const auto& b) { return a.door.id < b.door.id; });
        const auto hours =
            req->weekday() != 0
                ? services::weekday_hours(now, req->weekday())
                : services::consecutive_hours(
                      req->has_start_time() ? from_proto(req->start_time()) : now,
                      req->hours() != 0 ? req->hours() : kDefaultPredictionHours);
        services::NextOpenRule rule;
        rule.threshold = req->threshold() != 0.0 ? req->threshold() : kDefaultThreshold;
        const int horizon_h = req->horizon_hours() != 0 ? req->horizon_hours() : kDefaultHorizonHours;
        rule.horizon = std::chrono::hours(horizon_h);
        rule.observation_hold_s = observation_hold_s_;
        out->set_model(predictions_.model());
        to_proto(now, out->mutable_now());
        out->set_threshold(rule.threshold);
        out->set_horizon_hours(horizon_h);
        for (const auto& f : services::forecast_doors(now, predictions_, doors, hours, rule)) {
            forecast_to_proto(f, out->add_doors());
        }
        return grpc::Status::OK;
    });
}

grpc::Status EnvironmentServiceImpl::ListMeasurements(grpc::ServerContext*,
                                                      const v1::ListMeasurementsRequest* req,
                                                      v1::ListMeasurementsResponse* out) {
    return guarded("ListMeasurements", [&] {
        if (auto st = validate(*req); !st.ok()) return to_grpc(st);
        services::MeasurementFilter f;
        if (req->door_id() != 0) f.door_id = req->door_id();
        if (!req->robot_id().empty()) f.robot_id = req->robot_id();
        auto page = measurements_.list_measurements(f, req->page_size(), req->page_token());
        if (!page.ok()) return to_grpc(page.status());
        for (const auto& m : page->measurements) {
            auto* o = out->add_measurements();
            o->set_id(m.id);
            o->set_door_id(m.door_id);
            o->set_robot_id(m.robot_id.value_or(""));
            to_proto(m.measured_at, o->mutable_measured_at());
            o->set_open(m.open);
            o->set_source(m.source.value_or(""));
        }
        out->set_next_page_token(page->next_page_token);
        return grpc::Status::OK;
    });
}

grpc::Status EnvironmentServiceImpl::ImportMeasurements(grpc::ServerContext*,
                                                        const v1::ImportMeasurementsRequest* req,
                                                        v1::ImportMeasurementsResponse* out) {
    return guarded("ImportMeasurements", [&] {
        if (auto st = validate(*req); !st.ok()) return to_grpc(st);
        const auto batch = readings_from_proto(req->readings(), events_, out);
        auto outcome = events_.import_history(req->source(), batch);
        if (!outcome.ok()) return to_grpc(outcome.status());
        outcome_to_proto(*outcome, out);
        return grpc::Status::OK;
    });
}

grpc::Status EnvironmentServiceImpl::ReportDoorStates(grpc::ServerContext*,
                                                      const v1::ReportDoorStatesRequest* req,
                                                      v1::ReportDoorStatesResponse* out) {
    return guarded("ReportDoorStates", [&] {
        if (auto st = validate(*req); !st.ok()) return to_grpc(st);
        const auto batch = readings_from_proto(req->readings(), events_, out);
        auto outcome = events_.report_sensor_readings(req->sensor(), batch);
        if (!outcome.ok()) return to_grpc(outcome.status());
        outcome_to_proto(*outcome, out);
        return grpc::Status::OK;
    });
}

grpc::Status EnvironmentServiceImpl::ListChargingStations(grpc::ServerContext*,
                                                          const v1::ListChargingStationsRequest*,
                                                          v1::ListChargingStationsResponse* out) {
    return guarded("ListChargingStations", [&] {
        for (const auto& s : env_.list_stations()) to_proto(s, out->add_stations());
        return grpc::Status::OK;
    });
}

grpc::Status EnvironmentServiceImpl::UpdateChargingStation(
    grpc::ServerContext*, const v1::UpdateChargingStationRequest* req, v1::ChargingStation* out) {
    return guarded("UpdateChargingStation", [&] {
        if (auto st = validate(*req); !st.ok()) return to_grpc(st);
        const auto status = from_proto(req->status());
        std::optional<domain::RobotId> robot;
        if (!req->robot_id().empty()) robot = req->robot_id();
        auto st = env_.update_station_state(req->id(), *status, robot, req->battery_level(),
                                            domain::Seconds(req->remaining_seconds()), clock_.now());
        if (!st.ok()) return to_grpc(st);
        for (const auto& s : env_.list_stations()) {
            if (s.station.id == req->id()) to_proto(s, out);
        }
        return grpc::Status::OK;
    });
}

void to_proto(const services::RobotRecord& r, v1::Robot* o) {
    o->set_id(r.id);
    o->set_battery(r.battery_pct.value_or(0));
    if (r.pose) {
        o->mutable_pose()->set_x(r.pose->x_m);
        o->mutable_pose()->set_y(r.pose->y_m);
        o->mutable_pose()->set_yaw(r.pose->yaw_rad);
    }
    o->set_connected(r.connected);
    if (r.last_seen) to_proto(*r.last_seen, o->mutable_last_seen());
    if (r.factsheet) to_proto(*r.factsheet, o->mutable_factsheet());
}

grpc::Status EnvironmentServiceImpl::ListRobots(grpc::ServerContext*, const v1::ListRobotsRequest*,
                                                v1::ListRobotsResponse* out) {
    return guarded("ListRobots", [&] {
        for (const auto& r : env_.list_robots()) to_proto(r, out->add_robots());
        return grpc::Status::OK;
    });
}

grpc::Status EnvironmentServiceImpl::GetClock(grpc::ServerContext*, const v1::GetClockRequest*,
                                              v1::ClockInfo* out) {
    *out = clock_info_();
    return grpc::Status::OK;
}

grpc::Status EnvironmentServiceImpl::GetBuilding(grpc::ServerContext*, const v1::GetBuildingRequest*,
                                                 v1::Building* out) {
    return guarded("GetBuilding", [&] {
        *out = building_;
        for (const auto& d : env_.list_doors()) to_proto(d, out->add_doors());
        for (const auto& s : env_.list_stations()) to_proto(s, out->add_stations());
        return grpc::Status::OK;
    });
}

}  // namespace roomwise::api
