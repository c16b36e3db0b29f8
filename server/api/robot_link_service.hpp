#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include "db/task_repository.hpp"
#include "domain/clock.hpp"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "services/dispatcher.hpp"
#include "services/fleet_events.hpp"
#include "services/latency_histogram.hpp"

namespace roomwise::api {

/// roomwise.v1.RobotLink: one bidirectional stream per robot (thesis Figure 4.1). Reads run on
/// the stream's handler thread; writes (replies, and cancels from the user API) are serialised
/// per session.
class RobotLinkService final : public v1::RobotLink::Service {
public:
    struct Options {
        double lease_seconds = 120.0;  ///< simulated seconds
        std::size_t max_streams = 1000;
        /// An idle robot asks again after at least this much wall time (its NoTask's retry is
        /// raised to it); new work wakes idle robots at once (nudge_idle), so a fleet of idle
        /// robots at a high speed factor does not poll the allocator hundreds of times a second.
        double idle_retry_floor_wall_s = 2.0;
        /// Whether the stream's caller may say it is this robot (Hello.robot_id): OK, or the
        /// status the stream ends with (PERMISSION_DENIED). Empty: every id is accepted.
        std::function<grpc::Status(const grpc::ServerContext&, const std::string& robot_id)>
            check_robot_id;
        /// A second stream saying Hello with the id of a live stream is refused
        /// (ALREADY_EXISTS) unless the first has sent nothing for this long (wall); then the
        /// first is fenced: cancelled, and its tasks are the new stream's to keep or release.
        /// Robots send a state message every second.
        std::chrono::milliseconds takeover_after_quiet{10000};
    };

    RobotLinkService(services::Dispatcher& dispatcher, db::TaskRepository& tasks,
                     services::FleetEvents& events, const domain::Clock& clock,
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
    void on_hello(Session& s, const v1::Hello& hello);
    void on_task_request(Session& s, std::uint64_t seq, const v1::TaskRequest& req);
    void on_feedback(Session& s, std::uint64_t seq, const v1::TaskFeedback& fb);
    void on_result(Session& s, const v1::TaskResult& result);
    void on_state(Session& s, const v1::RobotState& state);
    /// Extends the leases of the robot's Running tasks; skipped unless `force` when the robot
    /// holds no task or the last renewal is younger than a quarter of the lease (wall time).
    void renew(Session& s, bool force = false);
    /// The robot's row in `robots`: written at once when `force` (connect) or on disconnect,
    /// otherwise noted as a heartbeat that the app writes with all others about every second
    /// (one commit per robot and second kept 200 robots' database busy: docs/benchmarks.md).
    void record_presence(Session& s, bool connected, std::optional<domain::TaskId> task,
                         bool force = false);
    /// Records a robot's result; throws db::DatabaseUnavailable while the database is away.
    void apply_result(Session& s, const v1::TaskResult& result);
    /// Applies the session's results that could not be stored before, oldest first (`late`:
    /// log each, as they are retries).
    void retry_unrecorded_results(Session& s, bool late);
    /// Ends the robot's Running tasks that are not in `keep` as failed (execute tasks go back
    /// to the queue, gather/charging tasks free their door/station) and returns the kept ids.
    std::vector<domain::TaskId> release_running(const domain::RobotId& robot,
                                                const std::set<domain::TaskId>& keep,
                                                const std::string& reason);

    services::Dispatcher& dispatcher_;
    db::TaskRepository& tasks_;
    services::FleetEvents& events_;
    const domain::Clock& clock_;
    std::function<v1::ClockInfo()> clock_info_;
    Options options_;

    mutable std::mutex mu_;
    std::map<domain::RobotId, std::shared_ptr<Session>> sessions_;
    std::atomic<std::size_t> streams_{0};
    services::LatencyHistogram latency_;
};

}  // namespace roomwise::api
