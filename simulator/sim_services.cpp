#include "simulator/sim_services.hpp"

#include <thread>

#include "absl/strings/str_cat.h"
#include "common/shutdown.hpp"
#include "spdlog/spdlog.h"

namespace roomwise::sim {

namespace v1 = roomwise::v1;

v1::StationStatus to_proto(StationState s) {
    switch (s) {
        case StationState::kFree: return v1::STATION_STATUS_FREE;
        case StationState::kCharging: return v1::STATION_STATUS_CHARGING;
        case StationState::kChargingFinished: return v1::STATION_STATUS_CHARGING_FINISHED;
    }
    return v1::STATION_STATUS_UNSPECIFIED;
}

void DoorBroadcaster::publish(v1::DoorBroadcast b) {
    {
        std::lock_guard lock(mu_);
        latest_ = std::move(b);
        ++version_;
    }
    cv_.notify_all();
}

bool DoorBroadcaster::wait_next(uint64_t* version, v1::DoorBroadcast* out, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mu_);
    if (!cv_.wait_for(lock, timeout, [&] { return stopped_ || version_ > *version; })) return false;
    if (stopped_) return false;
    *version = version_;
    *out = latest_;
    return true;
}

void DoorBroadcaster::stop() {
    {
        std::lock_guard lock(mu_);
        stopped_ = true;
    }
    cv_.notify_all();
}

grpc::Status DoorSensorsService::Subscribe(grpc::ServerContext* ctx, const v1::SubscribeDoorsRequest* req,
                                           grpc::ServerWriter<v1::DoorBroadcast>* writer) {
    spdlog::debug("door subscriber {} joined", req->robot_id());
    uint64_t version = 0;
    v1::DoorBroadcast b;
    while (!ctx->IsCancelled() && !common::Shutdown::requested()) {
        if (!broadcaster_.wait_next(&version, &b, std::chrono::milliseconds(200))) continue;
        if (!writer->Write(b)) break;
    }
    spdlog::debug("door subscriber {} left", req->robot_id());
    return grpc::Status::OK;
}

ChargingStationsService::ChargingStationsService(std::map<int, ChargingStation> stations,
                                                 const domain::Clock& clock, StationReporter reporter,
                                                 std::chrono::milliseconds tick,
                                                 std::chrono::milliseconds report_every)
    : stations_(std::move(stations)),
      clock_(clock),
      reporter_(std::move(reporter)),
      tick_(tick),
      report_every_(report_every) {}

void ChargingStationsService::report_all() {
    std::vector<StationSnapshot> all;
    {
        std::lock_guard lock(mu_);
        for (const auto& [id, s] : stations_) all.push_back(s.snapshot());
    }
    for (const auto& s : all) reporter_(s);
}

grpc::Status ChargingStationsService::Charge(grpc::ServerContext* ctx, const v1::ChargeRequest* req,
                                             grpc::ServerWriter<v1::ChargeProgress>* writer) {
    const std::string robot = req->robot_id();
    StationSnapshot snap;
    {
        std::lock_guard lock(mu_);
        auto it = stations_.find(req->station_id());
        if (it == stations_.end()) {
            return {grpc::StatusCode::NOT_FOUND, absl::StrCat("no charging station ", req->station_id())};
        }
        if (auto s = it->second.start(robot, req->battery(), req->charge_to()); !s.ok()) {
            return {s.code() == absl::StatusCode::kInvalidArgument ? grpc::StatusCode::INVALID_ARGUMENT
                                                                   : grpc::StatusCode::FAILED_PRECONDITION,
                    std::string(s.message())};
        }
        snap = it->second.snapshot();
    }
    spdlog::info("station {}: {} charging from {:.1f}% to {:.1f}%", snap.id, robot, req->battery(), req->charge_to());
    reporter_(snap);
    auto progress_of = [](const StationSnapshot& s) {
        v1::ChargeProgress p;
        p.set_battery(s.battery_pct);
        p.set_remaining_seconds(s.remaining_s);
        p.set_status(to_proto(s.state));
        return p;
    };
    bool client_gone = !writer->Write(progress_of(snap));
    auto last_sim = clock_.now();
    auto last_report = domain::steady_now();
    while (!client_gone && snap.state == StationState::kCharging && !ctx->IsCancelled() &&
           !common::Shutdown::requested()) {
        std::this_thread::sleep_for(tick_);
        const auto now = clock_.now();
        bool finished = false;
        {
            std::lock_guard lock(mu_);
            auto& st = stations_.at(req->station_id());
            finished = st.step(now - last_sim);
            snap = st.snapshot();
        }
        last_sim = now;
        client_gone = !writer->Write(progress_of(snap));
        if (finished || domain::steady_now() - last_report >= report_every_) {
            last_report = domain::steady_now();
            reporter_(snap);
        }
    }
    // The stream ends: the robot leaves and the station is free again.
    {
        std::lock_guard lock(mu_);
        auto& st = stations_.at(req->station_id());
        (void)st.leave(robot);
        snap = st.snapshot();
    }
    reporter_(snap);
    if (client_gone || ctx->IsCancelled()) {
        spdlog::info("station {}: {} left before the end of the charge", snap.id, robot);
        return {grpc::StatusCode::CANCELLED, "robot left the station"};
    }
    if (common::Shutdown::requested()) return {grpc::StatusCode::UNAVAILABLE, "simulator shutting down"};
    spdlog::info("station {}: {} charged, station free", snap.id, robot);
    return grpc::Status::OK;
}

}  // namespace roomwise::sim
