#include "vda5050_bridge/sensor_link.hpp"

#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <deque>
#include <mutex>
#include <optional>

#include "common/backoff.hpp"
#include "domain/clock.hpp"
#include "common/proto_convert.hpp"
#include "common/shutdown.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "spdlog/spdlog.h"

namespace roomwise::vda5050 {
namespace {
namespace v1 = roomwise::v1;
constexpr std::chrono::milliseconds kTick{500};
constexpr std::chrono::seconds kCallTimeout{10};
/// The server takes at most this many readings per call (api::kMaxSensorReadings).
constexpr std::size_t kMaxBatch = 1000;
/// Readings kept while the server is away; the oldest are dropped beyond it (logged).
constexpr std::size_t kMaxQueued = 100000;

bool retryable(grpc::StatusCode code) {
    return code == grpc::StatusCode::UNAVAILABLE || code == grpc::StatusCode::DEADLINE_EXCEEDED ||
           code == grpc::StatusCode::RESOURCE_EXHAUSTED || code == grpc::StatusCode::ABORTED ||
           code == grpc::StatusCode::INTERNAL || code == grpc::StatusCode::UNKNOWN;
}
}  // namespace

class SensorLink::Impl {
public:
    Impl(std::string sensor, std::shared_ptr<grpc::Channel> server)
        : sensor_(std::move(sensor)),
          stub_(v1::EnvironmentService::NewStub(std::move(server))),
          backoff_(std::chrono::milliseconds(200), std::chrono::milliseconds(5000), 17) {}

    void add(agent::DoorObservation o) {
        std::lock_guard lock(in_mu_);
        incoming_.push_back(o);
    }

    void run() {
        while (!common::Shutdown::requested()) {
            if (domain::steady_now() >= next_try_) {
                if (!have_server_clock_) fetch_clock();
                if (have_server_clock_) send_due();
            }
            common::Shutdown::wait_for(kTick);
        }
        if (!queue_.empty()) {
            spdlog::warn("{}: {} door sensor reading(s) not delivered at shutdown", sensor_,
                         queue_.size());
        }
    }

private:
    /// The server's clock, to date readings in its time (it may run simulated).
    void fetch_clock() {
        grpc::ClientContext ctx;
        ctx.set_deadline(std::chrono::system_clock::now() + kCallTimeout);
        v1::ClockInfo clock;
        const auto st = stub_->GetClock(&ctx, {}, &clock);
        if (!st.ok()) {
            failed("GetClock", st);
            return;
        }
        common::apply_clock_info(clock, server_clock_);
        have_server_clock_ = true;
        spdlog::info("{}: door sensors report to the server (clock speed {})", sensor_,
                     server_clock_.speed());
    }

    /// Moves new readings into the queue (in server time, with their ids) and sends the
    /// oldest batch; keeps it on a transient error, drops it on a permanent one.
    void send_due() {
        {
            std::lock_guard lock(in_mu_);
            for (auto o : incoming_) {
                o.measured_at = server_clock_.at(o.measured_at);  // wall -> server time
                queue_.push_back(o);
            }
            incoming_.clear();
        }
        if (queue_.size() > kMaxQueued) {
            spdlog::warn("{}: dropping {} undelivered door sensor reading(s)", sensor_,
                         queue_.size() - kMaxQueued);
            queue_.erase(queue_.begin(), queue_.end() - static_cast<long>(kMaxQueued));
        }
        while (!queue_.empty() && !common::Shutdown::requested()) {
            const std::size_t n = std::min(queue_.size(), kMaxBatch);
            v1::ReportDoorStatesRequest req;
            req.set_sensor(sensor_);
            for (std::size_t i = 0; i < n; ++i) {
                const auto& o = queue_[i];
                auto* r = req.add_readings();
                const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                                    o.measured_at.time_since_epoch())
                                    .count();
                r->set_id(std::to_string(o.door_id) + "@" + std::to_string(ms));
                r->set_door_id(o.door_id);
                *r->mutable_measured_at() = common::to_proto(o.measured_at);
                r->set_open(o.open);
            }
            grpc::ClientContext ctx;
            ctx.set_deadline(std::chrono::system_clock::now() + kCallTimeout);
            v1::ReportDoorStatesResponse resp;
            const auto st = stub_->ReportDoorStates(&ctx, req, &resp);
            if (!st.ok() && retryable(st.error_code())) {
                failed("ReportDoorStates", st);
                have_server_clock_ = false;  // the server may come back with another clock
                return;
            }
            if (!st.ok()) {
                spdlog::error("{}: the server refused {} door sensor reading(s): {} ({})", sensor_,
                              n, st.error_message(), static_cast<int>(st.error_code()));
            }
            for (const auto& r : resp.rejected()) {
                spdlog::warn("{}: reading {} rejected ({}): {}", sensor_, r.id(), r.reason(),
                             r.message());
            }
            queue_.erase(queue_.begin(), queue_.begin() + static_cast<long>(n));
            backoff_.reset();
        }
    }

    void failed(const char* call, const grpc::Status& st) {
        spdlog::warn("{}: {} failed ({}); retrying", sensor_, call, st.error_message());
        next_try_ = domain::steady_now() + backoff_.next();
    }

    std::string sensor_;
    std::unique_ptr<v1::EnvironmentService::Stub> stub_;
    common::Backoff backoff_;
    /// The server's clock (ClockInfo), valid while have_server_clock_.
    domain::ScaledClock server_clock_;
    bool have_server_clock_ = false;
    std::mutex in_mu_;
    std::deque<agent::DoorObservation> incoming_;
    std::deque<agent::DoorObservation> queue_;  ///< in server time, oldest first
    std::chrono::steady_clock::time_point next_try_{};
};

SensorLink::SensorLink(std::string sensor, std::shared_ptr<grpc::Channel> server)
    : impl_(std::make_unique<Impl>(std::move(sensor), std::move(server))) {}
SensorLink::~SensorLink() = default;
void SensorLink::add(agent::DoorObservation observation) { impl_->add(observation); }
void SensorLink::run() { impl_->run(); }

}  // namespace roomwise::vda5050
