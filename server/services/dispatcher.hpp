#pragma once

#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "allocator/allocator.hpp"
#include "allocator/open_possibility_table.hpp"
#include "db/task_repository.hpp"
#include "domain/clock.hpp"
#include "domain/fleet_state.hpp"
#include "planner/planner.hpp"
#include "services/claim_reservations.hpp"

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
    std::optional<domain::StationId> station;
    std::optional<domain::DoorId> door;
    double charge_to_pct = 100.0;
    std::chrono::seconds retry_after{0};   ///< idle only
};

/// Source of the current cost model (weights change at run time through the API).
using CostModelSource = std::function<domain::CostModel()>;

/// The task-request path of thesis 4.3.1: load the snapshot from the database, decide with the
/// pure allocator, claim the choice in one transaction (retrying the runner-ups, then a fresh
/// decision, when another robot or server won the race), and plan the full trajectory of what
/// was handed out. Decisions of concurrent requests are serialised (a millisecond or two each)
/// and see each other's reservations, so they pick different offers; snapshot loading, claims
/// and trajectory planning run in parallel.
class Dispatcher {
public:
    struct Options {
        std::chrono::seconds lease{120};
        int max_decisions = 3;  ///< fresh decisions after every runner-up lost its race
        /// How long this server keeps an offer it is claiming (or just claimed) out of its
        /// other requests' decisions (ClaimReservations), wall time.
        std::chrono::milliseconds reservation_hold{2000};
    };

    Dispatcher(db::TaskRepository& tasks, const allocator::Allocator& allocator,
               const planner::Planner& planner, const domain::Building& building,
               const domain::Clock& clock, CostModelSource model, Options options);

    /// Answers a robot's task request. Database loss surfaces as db::DatabaseUnavailable.
    absl::StatusOr<Assignment> request_task(const domain::TaskRequest& request);

    [[nodiscard]] const Options& options() const { return options_; }

private:
    absl::StatusOr<std::optional<Assignment>> try_claim(const domain::TaskRequest& request,
                                                        allocator::DecisionKind kind,
                                                        const allocator::Offer& offer,
                                                        const domain::CostModel& model,
                                                        domain::Timestamp now);

    db::TaskRepository& tasks_;
    const allocator::Allocator& allocator_;
    const planner::Planner& planner_;
    const domain::Building& building_;
    const domain::Clock& clock_;
    CostModelSource model_;
    Options options_;
    std::mutex decide_mu_;  ///< guards reservations_ and makes decide + reserve atomic
    ClaimReservations reservations_;
};

/// One line explaining an offer's cost terms, e.g. for logs and the dashboard.
[[nodiscard]] std::string explain(const allocator::Offer& offer);

}  // namespace roomwise::services
