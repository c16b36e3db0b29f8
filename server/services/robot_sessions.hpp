#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "domain/clock.hpp"
#include "domain/fleet_state.hpp"
#include "domain/geometry.hpp"
#include "domain/task.hpp"
#include "services/chain_result.hpp"
#include "services/dispatcher.hpp"
#include "services/fleet_events.hpp"
#include "services/ports/task_store.hpp"

namespace roomwise::services {

/// What a robot reported when its assignment ended (thesis table 4.5), as the adapter read it.
struct RobotResult {
    std::vector<domain::TaskId> task_ids;  ///< the assignment's tasks, in order
    std::int64_t attempt_token = 0;
    bool succeeded = false;
    /// Goals reached before the assignment ended; on a failure the next one is the one that
    /// failed and the ones after it were not attempted.
    int goals_reached = 0;
    std::string description;  ///< the robot's reason ("canceled" when the server stopped it)
    /// What the robot drove for each task (index as task_ids); nullopt where it sent nothing
    /// usable.
    std::vector<std::optional<domain::TaskOdometry>> odometry;
};

/// How the `index`-th task of `result` ends, and the reason stored with it: a chain that failed
/// at goal k succeeds its first k tasks, fails task k with the robot's reason and hands the rest
/// back as "not attempted" (a cancel stopping the assignment fails the uncanceled ones, so they
/// go back to the queue rather than to Canceled).
/// (services::chain_task_outcome, the one rule, applied to a RobotResult.)
using TaskEnding = ChainTaskOutcome;
[[nodiscard]] TaskEnding ending_of(const RobotResult& result, std::size_t index);

/// The server's view of one connected robot, kept per stream by the adapter and changed only by
/// RobotSessions, from the stream's read thread.
struct RobotSession {
    domain::RobotId robot_id;  ///< empty until the robot said who it is
    double battery_pct = 100.0;
    domain::Pose2 pose;
    std::optional<domain::TaskId> current_task;
    /// Results the robot sent that could not be stored yet, oldest first (the robot forgets a
    /// result once acked, so these are applied again later).
    std::deque<RobotResult> unrecorded_results;
    /// Simulated time of the last lease renewal.
    std::optional<domain::Timestamp> last_renew;
};

/// The answer to a task request: work (`assignment`), or no work with why and when to ask again.
struct TaskAnswer {
    std::optional<Assignment> assignment;
    std::string reason;          ///< no work only
    double retry_after_s = 0.0;  ///< no work only; simulated seconds
};

/// The answer to a task request that failed with `error` (store away: ask again sooner).
[[nodiscard]] TaskAnswer no_task_after(const absl::Status& error);

/// The lease handed out, in simulated seconds: `configured_s`, but in a sped-up simulation at
/// least kMinLeaseWallS of wall time, since robots renew it on the wall clock (RobotState about
/// once a second) and would otherwise lose tasks between two renewals.
inline constexpr double kMinLeaseWallS = 5.0;
[[nodiscard]] double effective_lease_seconds(double configured_s, const domain::Clock& clock);

/// The robot-session use cases of RobotLink (thesis 4.3): what the server does when a robot
/// connects, asks for work, reports progress, a result or its state, and disconnects. The
/// adapter (api::RobotLinkService) converts messages and calls these; it keeps the streams.
/// Store loss surfaces as the store's exception (services::StoreUnavailable), for the adapter to
/// map; a session's state stays consistent when one is thrown.
class RobotSessions {
public:
    struct Options {
        double lease_seconds = 120.0;  ///< simulated seconds (effective_lease_seconds)
        /// An idle robot asks again after at least this much wall time (its retry is raised to
        /// it); new work wakes idle robots at once, so a fleet of idle robots at a high speed
        /// factor does not poll the allocator hundreds of times a second.
        double idle_retry_floor_wall_s = 2.0;
    };
    /// Results kept per session while the store is away (a robot sends one per task).
    static constexpr std::size_t kMaxUnrecordedResults = 16;

    RobotSessions(Dispatcher& dispatcher, TaskStore& tasks, FleetEvents& events,
                  const domain::Clock& clock, Options options);

    [[nodiscard]] const Options& options() const { return options_; }

    /// The robot said Hello holding `robot_holds`. The server's word on what it holds is its
    /// Running tasks: those the robot no longer holds (it restarted) go back to the queue (or
    /// free their door/station); those it holds that went to someone else are not returned, so
    /// the robot drops them. Returns the ids it keeps. Call `welcomed` once it was told.
    std::vector<domain::TaskId> hello(RobotSession& s, const std::set<domain::TaskId>& robot_holds);
    /// After the welcome: renews the kept tasks' leases and records the robot connected now.
    void welcomed(RobotSession& s);

    /// A task request from battery (percent) and pose: first stores results still unrecorded
    /// (the robot no longer holds those tasks), then asks the dispatcher. Errors of the
    /// dispatcher are returned; an idle answer's retry is at least the wall floor.
    absl::StatusOr<TaskAnswer> request_task(RobotSession& s, double battery_pct,
                                            domain::Pose2 pose);

    /// Notes a reported battery (percent) and pose (either may be absent).
    static void observed(RobotSession& s, std::optional<double> battery_pct,
                         std::optional<domain::Pose2> pose);

    /// Extends the leases of the robot's Running tasks to now + lease; skipped unless `force`
    /// when the robot holds no task or the last renewal is younger than a quarter of the lease.
    void renew(RobotSession& s, bool force = false);

    /// A result: kept (once per attempt token; the oldest dropped beyond kMaxUnrecordedResults,
    /// the lease releases its tasks in the end), then every kept result is stored, oldest
    /// first. Throws while the store is away; the result stays kept for the next message.
    void result(RobotSession& s, RobotResult result);

    /// A state report (about once a second): renews the leases, stores kept results, notes a
    /// heartbeat.
    void state(RobotSession& s, std::optional<domain::TaskId> current_task);

    /// The robot described itself (Hello or later, e.g. a VDA 5050 factsheet that arrived after
    /// the vehicle connected): stored with the robot, replacing the one it had. Call after
    /// `welcomed` (the robot's row must exist). Returns the store's error (NOT_FOUND for a robot
    /// never recorded); throws while the store is away.
    absl::Status factsheet(const RobotSession& s, domain::RobotFactsheet factsheet);

    /// The stream ended: records the robot disconnected (a failure is ignored: the store may be
    /// why the stream ended, and the leases cover the rest).
    void disconnected(RobotSession& s);

private:
    /// Stores the session's kept results, oldest first (`late`: log each, as they are retries).
    void retry_unrecorded_results(RobotSession& s, bool late);
    void apply_result(RobotSession& s, const RobotResult& result);
    /// The robot's row: written at once when `force` (connect) or on disconnect, otherwise noted
    /// as a heartbeat written with all others about every second (one commit per robot and
    /// second kept 200 robots' database busy: docs/benchmarks.md).
    void record_presence(RobotSession& s, bool connected, std::optional<domain::TaskId> task,
                         bool force = false);

    Dispatcher& dispatcher_;
    TaskStore& tasks_;
    FleetEvents& events_;
    const domain::Clock& clock_;
    Options options_;
};

}  // namespace roomwise::services
