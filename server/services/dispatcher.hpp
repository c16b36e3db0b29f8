#pragma once

#include <array>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "allocator/allocator.hpp"
#include "allocator/open_possibility_table.hpp"
#include "domain/clock.hpp"
#include "domain/fleet_state.hpp"
#include "services/claim_reservations.hpp"
#include "services/fleet_board.hpp"
#include "services/latency_histogram.hpp"
#include "services/plan_board.hpp"
#include "services/ports/path_planner.hpp"
#include "services/ports/task_store.hpp"
#include "services/snapshot_cache.hpp"

namespace roomwise::services {

/// What a robot is told to do after a task request (thesis table 4.3), or why it idles.
struct Assignment {
    allocator::DecisionKind kind = allocator::DecisionKind::kIdle;
    std::vector<domain::Task> tasks;       ///< the claimed tasks, in execution order
    std::vector<allocator::Goal> goals;    ///< one per task, in order
    std::vector<std::optional<domain::DoorId>> goal_doors;  ///< door of each goal's room
    domain::Trajectory path;               ///< the full planned trajectory through all goals
    std::int64_t attempt_token = 0;
    double cost = 0.0;
    std::string explanation;
    /// An execute chain every door of which was below the attempt floor's deferral, handed
    /// out because the robot had nothing else (ExpectedCostConfig::idle_min_attempt_p).
    bool idle_attempt = false;
    std::optional<domain::StationId> station;
    std::optional<domain::DoorId> door;
    double charge_to_pct = 100.0;
    std::chrono::seconds retry_after{0};   ///< idle only
};

/// Where a task request's time goes (wall time per stage, every request), for /metrics.
struct DispatchStages {
    LatencyHistogram snapshot;  ///< loading the allocation snapshot from the database
    LatencyHistogram decide;    ///< waiting for and holding the decision section
    LatencyHistogram claim;     ///< claim transactions, runner-ups included
    LatencyHistogram plan;      ///< the full trajectory of what was handed out

    /// (name, histogram) pairs in request order.
    [[nodiscard]] std::array<std::pair<const char*, const LatencyHistogram*>, 4> named() const {
        return {{{"snapshot", &snapshot}, {"decide", &decide}, {"claim", &claim}, {"plan", &plan}}};
    }
};

/// Source of the current cost model (weights change at run time through the API).
using CostModelSource = std::function<domain::CostModel()>;

/// The task-request path of thesis 4.3.1: load the snapshot from the database (shared among
/// concurrent requests, SnapshotCache), decide with the
/// pure allocator, claim the choice in one transaction (retrying the runner-ups, then a fresh
/// decision, when another robot or server won the race), and plan the full trajectory of what
/// was handed out. Concurrent requests decide in parallel and then reserve what they chose;
/// an offer another request reserved meanwhile is dropped (the next runner-up moves up, or the
/// request decides again around the reservations), so concurrent requests pick different
/// offers without queueing behind one another's decisions. Only the offer being claimed is
/// reserved: runner-ups stay available to other requests until their turn comes.
class Dispatcher {
public:
    struct Options {
        std::chrono::seconds lease{120};
        int max_decisions = 3;  ///< fresh decisions after every runner-up lost its race
        /// How long this server keeps an offer it is claiming (or just claimed) out of its
        /// other requests' decisions (ClaimReservations), wall time.
        std::chrono::milliseconds reservation_hold{2000};
        /// How old (wall time) a shared snapshot may be for what this server does not count
        /// as a change: learned door possibilities, station states, other servers' writes
        /// (SnapshotCache). 0 loads one per request.
        std::chrono::milliseconds snapshot_max_age{100};
        /// An idle robot asks again no sooner than this (simulated; the server's idle retry
        /// floor, RobotSessions): when the fleet board expects it free again.
        std::chrono::seconds idle_retry_floor{0};
        /// The steady (wall) clock of the reservation hold, the snapshot age and the stage
        /// latencies; tests inject a manual one.
        domain::SteadyClock steady = domain::steady_now;
    };

    /// `plans`, when given, receives every decision's task plans (PlanBoard) and loses the
    /// plans of the tasks a claim hands out; it must outlive the dispatcher.
    Dispatcher(TaskStore& tasks, const allocator::Allocator& allocator, const PathPlanner& planner,
               const domain::Building& building, const domain::Clock& clock, CostModelSource model,
               Options options, PlanBoard* plans = nullptr);

    /// Answers a robot's task request. Store loss surfaces as the store's exception
    /// (services::StoreUnavailable, services/ports/store_errors.hpp).
    absl::StatusOr<Assignment> request_task(const domain::TaskRequest& request);

    [[nodiscard]] const Options& options() const { return options_; }
    [[nodiscard]] const DispatchStages& stages() const { return stages_; }
    [[nodiscard]] const SnapshotCache& snapshots() const { return snapshots_; }
    /// When and where the robots this dispatcher answered will be free (fed only while the
    /// allocator's fleet assignment is on).
    [[nodiscard]] const FleetBoard& fleet() const { return fleet_; }

private:
    using ReservationTime = ClaimReservations::Time;
    /// Decisions in a row whose every offer another request reserved first, before the
    /// snapshot is loaded again.
    static constexpr int kDecideAttempts = 3;

    struct Decided {
        allocator::Decision decision;
        bool saw_reservations = false;  ///< other requests' reservations were left out
    };

    /// request_task without the fleet board's bookkeeping.
    absl::StatusOr<Assignment> decide_and_claim(const domain::TaskRequest& request);

    /// Decides without holding the lock, then keeps the offers no concurrent decision reserved
    /// meanwhile, in rank order, and reserves the first. nullopt when every attempt's offers
    /// were all taken.
    std::optional<Decided> decide_and_reserve(
        domain::Timestamp now, const domain::TaskRequest& request,
        const domain::AllocationSnapshot& snapshot, const domain::CostModel& model,
        const allocator::AllocateOptions& excluded, ReservationTime snapshot_loaded);

    absl::StatusOr<std::optional<Assignment>> try_claim(const domain::TaskRequest& request,
                                                        allocator::DecisionKind kind,
                                                        const allocator::Offer& offer,
                                                        const domain::CostModel& model,
                                                        domain::Timestamp now);

    /// Whether the allocator plans with the other robots (ExpectedCostConfig::fleet).
    [[nodiscard]] bool fleet_assignment() const;
    /// Records in fleet_ when and where `answer`'s robot will be free.
    void note_answer(const domain::TaskRequest& request, const Assignment& answer,
                     domain::Timestamp now);

    TaskStore& tasks_;
    const allocator::Allocator& allocator_;
    const PathPlanner& planner_;
    const domain::Building& building_;
    const domain::Clock& clock_;
    CostModelSource model_;
    Options options_;
    PlanBoard* plans_;
    std::mutex reservations_mu_;  ///< guards reservations_ (held for bookkeeping only)
    ClaimReservations reservations_;
    SnapshotCache snapshots_;
    DispatchStages stages_;
    FleetBoard fleet_;
};

/// One line explaining an offer's cost terms, e.g. for logs and the dashboard.
[[nodiscard]] std::string explain(const allocator::Offer& offer);

}  // namespace roomwise::services
