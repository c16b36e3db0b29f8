#include "api/convert.hpp"

#include <chrono>
#include <cstdio>

namespace roomwise::api {

grpc::Status to_grpc(const absl::Status& s) {
    if (s.ok()) return grpc::Status::OK;
    // absl::StatusCode and grpc::StatusCode share the canonical numbering (google/rpc/code.proto).
    return {static_cast<grpc::StatusCode>(s.code()), std::string(s.message())};
}

void to_proto(domain::Timestamp t, google::protobuf::Timestamp* out) {
    using namespace std::chrono;
    const auto ns = duration_cast<nanoseconds>(t.time_since_epoch()).count();
    auto secs = ns / 1'000'000'000;
    auto nanos = ns % 1'000'000'000;
    if (nanos < 0) {
        nanos += 1'000'000'000;
        --secs;
    }
    out->set_seconds(secs);
    out->set_nanos(static_cast<int>(nanos));
}

domain::Timestamp from_proto(const google::protobuf::Timestamp& t) {
    using namespace std::chrono;
    // system_clock counts 64-bit nanoseconds (years 1677..2262) while a protobuf Timestamp spans
    // years 1..9999: saturate instead of overflowing, which turned e.g. 2999 into 1829.
    constexpr auto kMaxSeconds = duration_cast<seconds>(domain::Duration::max()).count() - 1;
    constexpr auto kMinSeconds = duration_cast<seconds>(domain::Duration::min()).count() + 1;
    if (t.seconds() >= kMaxSeconds) return domain::Timestamp::max();
    if (t.seconds() <= kMinSeconds) return domain::Timestamp::min();
    return domain::Timestamp(duration_cast<domain::Duration>(seconds(t.seconds()) +
                                                             nanoseconds(t.nanos())));
}

v1::TaskType to_proto(domain::TaskType t) {
    switch (t) {
        case domain::TaskType::kGatherEnvironmentInfo: return v1::TASK_TYPE_GATHER_ENVIRONMENT_INFO;
        case domain::TaskType::kExecute: return v1::TASK_TYPE_EXECUTE;
        case domain::TaskType::kCharging: return v1::TASK_TYPE_CHARGING;
    }
    return v1::TASK_TYPE_UNSPECIFIED;
}

std::optional<domain::TaskType> from_proto(v1::TaskType t) {
    switch (t) {
        case v1::TASK_TYPE_GATHER_ENVIRONMENT_INFO: return domain::TaskType::kGatherEnvironmentInfo;
        case v1::TASK_TYPE_EXECUTE: return domain::TaskType::kExecute;
        case v1::TASK_TYPE_CHARGING: return domain::TaskType::kCharging;
        default: return std::nullopt;
    }
}

v1::TaskStatus to_proto(domain::TaskStatus s) {
    switch (s) {
        case domain::TaskStatus::kPending: return v1::TASK_STATUS_PENDING;
        case domain::TaskStatus::kRunning: return v1::TASK_STATUS_RUNNING;
        case domain::TaskStatus::kRanToCompletion: return v1::TASK_STATUS_RAN_TO_COMPLETION;
        case domain::TaskStatus::kCanceled: return v1::TASK_STATUS_CANCELED;
        case domain::TaskStatus::kError: return v1::TASK_STATUS_ERROR;
    }
    return v1::TASK_STATUS_UNSPECIFIED;
}

std::optional<domain::TaskStatus> from_proto(v1::TaskStatus s) {
    switch (s) {
        case v1::TASK_STATUS_PENDING: return domain::TaskStatus::kPending;
        case v1::TASK_STATUS_RUNNING: return domain::TaskStatus::kRunning;
        case v1::TASK_STATUS_RAN_TO_COMPLETION: return domain::TaskStatus::kRanToCompletion;
        case v1::TASK_STATUS_CANCELED: return domain::TaskStatus::kCanceled;
        case v1::TASK_STATUS_ERROR: return domain::TaskStatus::kError;
        default: return std::nullopt;
    }
}

v1::StationStatus to_proto(domain::StationStatus s) {
    switch (s) {
        case domain::StationStatus::kFree: return v1::STATION_STATUS_FREE;
        case domain::StationStatus::kCharging: return v1::STATION_STATUS_CHARGING;
        case domain::StationStatus::kChargingFinished: return v1::STATION_STATUS_CHARGING_FINISHED;
        case domain::StationStatus::kReserved: return v1::STATION_STATUS_RESERVED;
    }
    return v1::STATION_STATUS_UNSPECIFIED;
}

std::optional<domain::StationStatus> from_proto(v1::StationStatus s) {
    switch (s) {
        case v1::STATION_STATUS_FREE: return domain::StationStatus::kFree;
        case v1::STATION_STATUS_CHARGING: return domain::StationStatus::kCharging;
        case v1::STATION_STATUS_CHARGING_FINISHED: return domain::StationStatus::kChargingFinished;
        case v1::STATION_STATUS_RESERVED: return domain::StationStatus::kReserved;
        default: return std::nullopt;
    }
}

void to_proto(const domain::Task& t, v1::Task* out) {
    out->set_id(t.id);
    out->set_type(to_proto(t.type));
    out->set_status(to_proto(t.status));
    out->set_priority(t.priority);
    out->set_target_id(t.target_id);
    out->mutable_target()->set_x(t.target.x_m);
    out->mutable_target()->set_y(t.target.y_m);
    out->set_room_id(t.target_room.value_or(0));
    out->set_robot_id(t.robot_id.value_or(""));
    out->set_dependency(t.dependency.value_or(0));
    out->set_description(t.description);
    out->set_attempts(t.attempts);
    out->set_last_error(t.last_error);
    to_proto(t.created_at, out->mutable_created_at());
    if (t.earliest_start) to_proto(*t.earliest_start, out->mutable_earliest_start());
    if (t.start_time) to_proto(*t.start_time, out->mutable_start_time());
    if (t.finish_time) to_proto(*t.finish_time, out->mutable_finish_time());
    if (t.odometry) {
        out->set_distance_m(t.odometry->distance_m);
        out->set_energy_pct(t.odometry->energy_pct);
        out->set_drive_seconds(t.odometry->drive_s);
    }
    if (t.deadline) to_proto(*t.deadline, out->mutable_deadline());
}

void to_proto(const services::PostedPlan& p, v1::DispatchPlan* out) {
    out->set_p_success(p.plan.p_success);
    to_proto(p.plan.planned_start, out->mutable_planned_start());
    to_proto(p.plan.eta, out->mutable_eta());
    out->set_deferred(p.plan.deferred);
    to_proto(p.planned_at, out->mutable_planned_at());
}

void to_proto(const domain::Task& t, const services::PlanBoard* plans, v1::Task* out) {
    to_proto(t, out);
    if (plans == nullptr) return;
    if (const auto p = plans->plan_for(t)) to_proto(*p, out->mutable_plan());
}

void to_proto(const domain::Room& r, v1::Room* out) {
    out->set_id(r.id);
    out->set_name(r.name);
    out->set_kind(r.kind);
    out->set_x_min(r.x_min_m);
    out->set_x_max(r.x_max_m);
    out->set_y_min(r.y_min_m);
    out->set_y_max(r.y_max_m);
}

void to_proto(const domain::DoorState& d, v1::Door* out) {
    out->set_id(d.door.id);
    out->set_name(d.door.name);
    out->mutable_position()->set_x(d.door.position.x_m);
    out->mutable_position()->set_y(d.door.position.y_m);
    out->set_room_id(d.door.room_id);
    if (d.open) out->set_open(*d.open);
    if (d.last_update) to_proto(*d.last_update, out->mutable_last_update());
    out->set_is_used(d.is_used);
}

void to_proto(const domain::StationState& s, v1::ChargingStation* out) {
    out->set_id(s.station.id);
    out->set_name(s.station.name);
    out->mutable_position()->set_x(s.station.position.x_m);
    out->mutable_position()->set_y(s.station.position.y_m);
    out->set_status(to_proto(s.status));
    out->set_robot_id(s.robot_id.value_or(""));
    out->set_battery_level(s.battery_level_pct);
    out->set_remaining_seconds(s.remaining.count());
}

namespace {
std::string hms(std::chrono::seconds s) {
    const long v = s.count();
    char buf[64];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", v / 3600, (v / 60) % 60, v % 60);
    return buf;
}
}  // namespace

void to_proto(const domain::OpenPossibility& p, v1::OpenPossibility* out) {
    out->set_door_id(p.door_id);
    out->set_weekday(p.iso_weekday);
    out->set_start_time(hms(p.slot_start));
    // The thesis writes slots as 10:00:00-10:59:59: an inclusive end.
    out->set_end_time(hms(p.slot_end - std::chrono::seconds(1)));
    out->set_init_possibility(p.init_possibility);
    out->set_possibility(p.possibility);
    out->set_opened(p.opened);
    out->set_total(p.total);
}

void to_proto(const domain::CostModel& m, v1::Weights* out) {
    auto* e = out->mutable_execute();
    e->set_battery(m.execute.battery);
    e->set_waiting(m.execute.waiting);
    e->set_possibility(m.execute.possibility);
    e->set_priority(m.execute.priority);
    e->set_threshold(m.execute.threshold);
    auto* d = out->mutable_door();
    d->set_battery(m.door.battery);
    d->set_time(m.door.time);
    d->set_possibility(m.door.possibility);
    d->set_is_used(m.door.is_used);
    auto* s = out->mutable_station();
    s->set_battery(m.station.battery);
    s->set_time(m.station.time);
    auto* t = out->mutable_thresholds();
    t->set_charging_battery(m.thresholds.charging_battery_pct);
    t->set_reserve_battery(m.thresholds.reserve_battery_pct);
    t->set_charge_target(m.thresholds.charge_target_pct);
    t->set_gather_enabled(m.thresholds.gather_enabled);
}

domain::CostModel from_proto(const v1::Weights& w) {
    domain::CostModel m;
    m.execute.battery = w.execute().battery();
    m.execute.waiting = w.execute().waiting();
    m.execute.possibility = w.execute().possibility();
    m.execute.priority = w.execute().priority();
    m.execute.threshold = w.execute().threshold();
    m.door.battery = w.door().battery();
    m.door.time = w.door().time();
    m.door.possibility = w.door().possibility();
    m.door.is_used = w.door().is_used();
    m.station.battery = w.station().battery();
    m.station.time = w.station().time();
    m.thresholds.charging_battery_pct = w.thresholds().charging_battery();
    m.thresholds.reserve_battery_pct = w.thresholds().reserve_battery();
    m.thresholds.charge_target_pct = w.thresholds().charge_target();
    m.thresholds.gather_enabled = w.thresholds().gather_enabled();
    return m;
}

}  // namespace roomwise::api
