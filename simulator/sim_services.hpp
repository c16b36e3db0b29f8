#pragma once

#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>

#include "domain/clock.hpp"
#include "roomwise/v1/simulation.grpc.pb.h"
#include "simulator/charging_station.hpp"

namespace roomwise::sim {

/// The latest door broadcast, handed to every subscriber stream.
class DoorBroadcaster {
public:
    void publish(roomwise::v1::DoorBroadcast b);
    /// Wait (up to `timeout`) for a broadcast newer than `*version`; false on timeout or stop.
    bool wait_next(uint64_t* version, roomwise::v1::DoorBroadcast* out, std::chrono::milliseconds timeout);
    void stop();

private:
    std::mutex mu_;
    std::condition_variable cv_;
    roomwise::v1::DoorBroadcast latest_;
    uint64_t version_ = 0;
    bool stopped_ = false;
};

/// DoorSensors.Subscribe: one server stream per subscriber, every broadcast.
class DoorSensorsService final : public roomwise::v1::DoorSensors::Service {
public:
    explicit DoorSensorsService(DoorBroadcaster& broadcaster) : broadcaster_(broadcaster) {}
    grpc::Status Subscribe(grpc::ServerContext* ctx, const roomwise::v1::SubscribeDoorsRequest* req,
                           grpc::ServerWriter<roomwise::v1::DoorBroadcast>* writer) override;

private:
    DoorBroadcaster& broadcaster_;
};

/// Called with a station's state at each transition and periodically while charging.
using StationReporter = std::function<void(const StationSnapshot&)>;

/// ChargingStations.Charge: runs the station node's state machine for one robot visit.
class ChargingStationsService final : public roomwise::v1::ChargingStations::Service {
public:
    ChargingStationsService(std::map<int, ChargingStation> stations, const domain::Clock& clock,
                            StationReporter reporter, std::chrono::milliseconds tick,
                            std::chrono::milliseconds report_every);
    grpc::Status Charge(grpc::ServerContext* ctx, const roomwise::v1::ChargeRequest* req,
                        grpc::ServerWriter<roomwise::v1::ChargeProgress>* writer) override;
    /// Report every station once (at start).
    void report_all();

private:
    std::mutex mu_;
    std::map<int, ChargingStation> stations_;
    const domain::Clock& clock_;
    StationReporter reporter_;
    std::chrono::milliseconds tick_;
    std::chrono::milliseconds report_every_;
};

[[nodiscard]] roomwise::v1::StationStatus to_proto(StationState s);

}  // namespace roomwise::sim
