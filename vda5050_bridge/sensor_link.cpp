#include "vda5050_bridge/sensor_link.hpp"

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <deque>
#include <mutex>
#include <thread>

#include "common/backoff.hpp"
#include "common/clock.hpp"
#include "common/proto_convert.hpp"
#include "common/shutdown.hpp"
#include "robot_agent/measurement_outbox.hpp"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "spdlog/spdlog.h"
#include "vda5050_bridge/server_time.hpp"

namespace roomwise::vda5050 {
namespace {
namespace v1 = roomwise::v1;
constexpr std::chrono::milliseconds kTick{200};
}  // namespace

class SensorLink::Impl {
public:
    Impl(std::string robot_id, std::shared_ptr<grpc::Channel> server)
        : robot_id_(std::move(robot_id)),
          stub_(v1::RobotLink::NewStub(server)),
          outbox_(static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                            common::wall_now().time_since_epoch())
                                            .count()),
                  std::chrono::milliseconds(3000)),
          backoff_(std::chrono::milliseconds(200), std::chrono::milliseconds(5000), 17) {
        const auto now = common::wall_now();
        server_time_ = ServerTime{now, now, 1.0};
    }

    void add(agent::DoorObservation o) {
        std::lock_guard lock(in_mu_);
        incoming_.push_back(o);
    }

    void run() {
        while (!common::Shutdown::requested()) {
            if (!stream_ && common::steady_now() >= next_connect_) connect();
            tick();
            common::Shutdown::wait_for(kTick);
        }
        disconnect("shutdown");
    }

private:
    void connect() {
        ctx_ = std::make_unique<grpc::ClientContext>();
        stream_ = stub_->Connect(ctx_.get());
        seq_ = 0;
        welcomed_ = false;
        reader_done_ = false;
        v1::RobotMessage m;
        m.mutable_hello()->set_robot_id(robot_id_);
        m.mutable_hello()->set_battery(
            100.0);  // a sensor network has no battery the server should plan with
        m.mutable_hello()->set_agent_version("roomwise-vda5050 door sensors");
        if (!send(std::move(m))) return;
        reader_ = std::thread([this] {
            v1::ServerMessage msg;
            while (stream_->Read(&msg)) {
                std::lock_guard lock(server_mu_);
                server_inbox_.push_back(msg);
            }
            reader_done_ = true;
        });
    }

    void disconnect(const std::string& why) {
        if (!stream_) return;
        if (!reader_done_) ctx_->TryCancel();
        if (reader_.joinable()) reader_.join();
        const auto st = stream_->Finish();
        if (why != "shutdown")
            spdlog::warn("{}: stream closed ({}; {})", robot_id_, why, st.error_message());
        stream_.reset();
        ctx_.reset();
        welcomed_ = false;
        outbox_.mark_all_unsent();
        next_connect_ = common::steady_now() + backoff_.next();
    }

    bool send(v1::RobotMessage m) {
        if (!stream_) return false;
        m.set_seq(++seq_);
        if (!stream_->Write(m)) {
            disconnect("write failed");
            return false;
        }
        return true;
    }

    void tick() {
        std::deque<agent::DoorObservation> incoming;
        {
            std::lock_guard lock(in_mu_);
            incoming.swap(incoming_);
        }
        for (auto o : incoming) {
            o.measured_at = server_time_.at(o.measured_at);
            outbox_.add(o);
        }
        if (!stream_) return;
        std::deque<v1::ServerMessage> messages;
        {
            std::lock_guard lock(server_mu_);
            messages.swap(server_inbox_);
        }
        for (const auto& m : messages) {
            if (m.has_welcome()) {
                welcomed_ = true;
                backoff_.reset();
                if (m.welcome().has_clock()) {
                    const auto& c = m.welcome().clock();
                    server_time_ = ServerTime{common::from_proto(c.epoch()),
                                              common::from_proto(c.wall_anchor()),
                                              c.speed() > 0 ? c.speed() : 1.0};
                }
                spdlog::info("{}: door sensors connected to the server", robot_id_);
            } else if (m.has_ack()) {
                if (!m.ack().ok())
                    spdlog::warn("{}: server rejected message {}: {}", robot_id_, m.ack().seq(),
                                 m.ack().error());
                outbox_.acknowledge(common::settled_measurement_ids(m.ack()));
            }
        }
        if (reader_done_) {
            disconnect("stream ended");
            return;
        }
        if (!welcomed_) return;
        const auto due = outbox_.take_due(common::steady_now());
        if (due.empty()) return;
        v1::RobotMessage m;
        auto* f = m.mutable_feedback();
        f->set_battery(100.0);
        for (const auto& d : due) {
            auto* dm = f->add_measurements();
            dm->set_robot_id(robot_id_);
            dm->set_door_id(d.observation.door_id);
            *dm->mutable_measured_at() = common::to_proto(d.observation.measured_at);
            dm->set_open(d.observation.open);
            dm->set_measurement_id(d.id);
        }
        send(std::move(m));
    }

    std::string robot_id_;
    std::unique_ptr<v1::RobotLink::Stub> stub_;
    agent::MeasurementOutbox outbox_;
    common::Backoff backoff_;
    ServerTime server_time_;
    std::mutex in_mu_;
    std::deque<agent::DoorObservation> incoming_;
    std::unique_ptr<grpc::ClientContext> ctx_;
    std::unique_ptr<grpc::ClientReaderWriter<v1::RobotMessage, v1::ServerMessage>> stream_;
    std::thread reader_;
    std::atomic<bool> reader_done_{false};
    std::mutex server_mu_;
    std::deque<v1::ServerMessage> server_inbox_;
    uint64_t seq_ = 0;
    bool welcomed_ = false;
    std::chrono::steady_clock::time_point next_connect_;
};

SensorLink::SensorLink(std::string robot_id, std::shared_ptr<grpc::Channel> server)
    : impl_(std::make_unique<Impl>(std::move(robot_id), std::move(server))) {}
SensorLink::~SensorLink() = default;
void SensorLink::add(agent::DoorObservation observation) { impl_->add(observation); }
void SensorLink::run() { impl_->run(); }

}  // namespace roomwise::vda5050
