#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "domain/clock.hpp"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "services/fleet_events.hpp"
#include "services/latency_histogram.hpp"
#include "services/robot_sessions.hpp"

namespace roomwise::api {

/// roomwise.v1.RobotLink: one bidirectional stream per robot (thesis Figure 4.1). Reads run on
/// the stream's handler thread; writes (replies, and cancels from the user API) are serialised
/// per session. Converts proto <-> domain and calls services::RobotSessions; what is decided
/// here is about streams only (the first message, one live stream per robot, idle robots to
/// wake).
class RobotLinkService final : public v1::RobotLink::Service {
public:
    struct Options {
        std::size_t max_streams = 1000;
        /// Whether the stream's caller may say it is this robot (Hello.robot_id): OK, or the
        /// status the stream ends with (PERMISSION_DENIED). Empty: every id is accepted.
        std::function<grpc::Status(const grpc::ServerContext&, const std::string& robot_id)>
            check_robot_id;
        /// A second stream saying Hello with the id of a live stream is refused
        /// (ALREADY_EXISTS) unless the first has sent nothing for this long (wall); then the
        /// first is fenced: cancelled, and its tasks are the new stream's to keep or release.
        /// Robots send a state message every second.
        std::chrono::milliseconds takeover_after_quiet{10000};
        /// The steady (wall) clock of stream quietness and request latency.
        domain::SteadyClock steady = domain::steady_now;
    };

    /// What robots ask is answered by `sessions` (leases, results, releases) and `events`
    /// (measurements); this class converts messages and keeps the streams.
    RobotLinkService(services::RobotSessions& sessions, services::FleetEvents& events,
                     std::function<v1::ClockInfo()> clock_info, Options options);

    grpc::Status Connect(grpc::ServerContext* ctx,
                         grpc::ServerReaderWriter<v1::ServerMessage, v1::RobotMessage>* stream) override;

    /// Sends CancelTask to `robot` if it is connected; false otherwise.
    bool notify_cancel(const domain::RobotId& robot, const std::vector<domain::TaskId>& task_ids,
                       const std::string& reason);

    [[nodiscard]] std::size_t connected() const;
    /// Open streams, including ones that have not said Hello yet.
    [[nodiscard]] std::size_t streams() const { return streams_.load(); }

    /// Tells up to `n` idle robots (their last answer was NoTask) to ask again now, e.g. after
    /// new tasks were submitted. Returns how many were told.
    std::size_t nudge_idle(std::size_t n);

    /// Latency of answering task requests (decision, claim, planning), for /metrics.
    [[nodiscard]] const services::LatencyHistogram& request_latency() const { return latency_; }

private:
    struct Session;
    void handle(Session& s, const v1::RobotMessage& msg);
    /// Makes `s` the stream of `robot_id` (see Options::takeover_after_quiet).
    grpc::Status claim_identity(Session& s, const domain::RobotId& robot_id);
    /// Welcomes the robot; the status is that of storing its factsheet (OK without one), for
    /// the Hello's Ack.
    absl::Status on_hello(Session& s, const v1::Hello& hello);
    void on_task_request(Session& s, std::uint64_t seq, const v1::TaskRequest& req);
    void on_feedback(Session& s, std::uint64_t seq, const v1::TaskFeedback& fb);
    void on_result(Session& s, const v1::TaskResult& result);
    void on_state(Session& s, const v1::RobotState& state);
    absl::Status on_factsheet(Session& s, const v1::RobotFactsheet& factsheet);

    services::RobotSessions& sessions_;
    services::FleetEvents& events_;
    std::function<v1::ClockInfo()> clock_info_;
    Options options_;

    mutable std::mutex mu_;
    std::map<domain::RobotId, std::shared_ptr<Session>> streams_by_robot_;
    std::atomic<std::size_t> streams_{0};
    services::LatencyHistogram latency_;
};

}  // namespace roomwise::api
