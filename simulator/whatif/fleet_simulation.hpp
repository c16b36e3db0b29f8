#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "allocator/allocator.hpp"
#include "allocator/open_possibility_table.hpp"
#include "app/config.hpp"
#include "domain/clock.hpp"
#include "domain/weights.hpp"
#include "eval_results/run_results.hpp"
#include "memory/memory_environment_store.hpp"
#include "memory/memory_measurement_store.hpp"
#include "memory/memory_task_store.hpp"
#include "planner/planner.hpp"
#include "prediction/shared_predictor.hpp"
#include "robot_agent/robot_core.hpp"
#include "services/dispatcher.hpp"
#include "services/fleet_recorder.hpp"
#include "services/task_submission.hpp"
#include "simulator/door_schedule.hpp"
#include "world/world.hpp"

namespace roomwise::whatif {

/// How a what-if run mirrors the real fleet (docs/evaluation.md, "Fast engine").
struct FleetOptions {
    int robots = 10;
    double day_hours = 10.0;
    double rate_per_hour = 60.0;   ///< execute submissions per simulated hour (roomwise-sim)
    double chain_fraction = 0.2;
    /// Share of submissions given a deadline deadline_min minutes after arrival
    /// (sim::WorkloadConfig; 0: none, the tasks are the same either way).
    double deadline_fraction = 0.0;
    double deadline_min = 30.0;
    int seed = 1;                  ///< the run's seed; day d uses seed x 100 + d (roomwise-eval)
    std::string strategy = "aware";
    /// The real fleet's clock speed being mirrored: the agents' 50 ms tick, the simulator's
    /// 500 ms door broadcast, the agents' 200 ms least retry and the server's 5 s least lease
    /// are that much simulated time at this speed (roomwise-eval runs at 300x).
    double speed = 300.0;
    /// The server's idle retry floor in simulated seconds (roomwise-eval --idle-retry-sim-s).
    double idle_retry_floor_s = 60.0;
    /// Ticks between a task request and the robot receiving its answer (the round trip).
    int answer_delay_ticks = 1;
    double charge_rate_pct_per_s = 100.0 / 1800.0;  ///< roomwise-sim --charge-rate
    /// The server's settings (predictor, slots, prior strength, lease, robot and planner);
    /// defaults as roomwise-server's.
    app::Config server;
    /// The server's weights (as SetWeights would leave them) before the strategy's changes
    /// (weights_for); the defaults unless a tuner or a caller sets them.
    domain::CostModel weights;
};

/// One decision the engine's Dispatcher made: for the faithfulness test and tracing.
struct DecisionRecord {
    domain::Timestamp now;
    domain::TaskRequest request;
    domain::AllocationSnapshot snapshot;  ///< the store's snapshot just before the request
    services::Assignment assignment;
};

/// One finished attempt of a robot (for tracing: where trips fail and why).
struct AttemptRecord {
    domain::Timestamp dispatched;  ///< when the robot started it
    domain::Timestamp finished;
    std::string robot;
    agent::TaskOutcome outcome;
    /// The door of each goal (0: none), in goal order; outcome.goals_reached says how far it got.
    std::vector<int> goal_doors;
    /// What the server's store knew of the first goal's door when the robot was sent: its last
    /// measured state and that measurement's age (nullopt: never measured, or no door).
    std::optional<bool> door_seen_open;
    double door_seen_age_s = 0.0;
};

/// The what-if engine: the production decision path (services::Dispatcher over the allocator,
/// the OMPL planner and the predictor or table, on the in-memory stores, with FleetRecorder
/// learning from the robots' measurements), robots made of the agent's RobotCore (motion,
/// battery eq. 3.1, door sensing, navigation timer), and the simulator's door sampler,
/// charging-station state machine and workload generator, all on one virtual clock in one
/// thread. Time moves in ticks; nothing sleeps.
class FleetSimulation {
public:
    /// Precondition: `world` and `schedule` outlive the simulation. INVALID_ARGUMENT for an
    /// unknown strategy or predictor (as the server would refuse them).
    static absl::StatusOr<std::unique_ptr<FleetSimulation>> create(const world::World& world,
                                                                   const sim::DoorSchedule& schedule,
                                                                   FleetOptions options);
    ~FleetSimulation();

    /// Runs day `day` (1-based) from `start` for day_hours: fresh simulator and agents (as
    /// roomwise-eval restarts them), the same server state (stores, learning) as before.
    void run_day(int day, domain::Timestamp start);

    /// Every task of the run so far, as the results document counts them.
    [[nodiscard]] std::vector<eval::TaskRecord> task_records() const;
    /// The open-possibility slots as the server's table holds them (ListOpenPossibilities);
    /// with a predictor other than the table, each slot's possibility is the model's forecast
    /// for the middle of that slot's next occurrence (the counts stay the table's).
    [[nodiscard]] std::vector<eval::PossibilitySlot> possibility_slots() const;
    /// The simulator's ground truth for the learning metrics.
    [[nodiscard]] eval::Truth truth() const;
    /// The weights this run allocates with.
    [[nodiscard]] const domain::CostModel& model() const { return model_; }
    [[nodiscard]] const memory::MemoryTaskStore& store() const { return *store_; }

    /// Called after every task request the Dispatcher answered.
    void on_decision(std::function<void(const DecisionRecord&)> hook) { hook_ = std::move(hook); }
    /// Called after every attempt a robot finished (succeeded or not).
    void on_attempt(std::function<void(const AttemptRecord&)> hook) { attempt_hook_ = std::move(hook); }
    /// The lookup the allocator reads door possibilities from (table or predictor).
    [[nodiscard]] const domain::OpenPossibilityLookup& lookup() const;
    [[nodiscard]] const planner::Planner& planner() const { return *planner_; }

    struct Counters {
        std::uint64_t requests = 0, assignments = 0, submissions = 0, measurements = 0;
    };
    /// The attempt-floor audit (issue 16/18): every goal of every execute hand-out whose room
    /// has a door the robot must pass to reach it, and those the active lookup gave less than the expected policy's floor
    /// (config expected_min_attempt_p) at the goal's expected arrival, over the allocator's
    /// arrival window. Those are split by what allows them: the door seen open within the
    /// observation hold before the hand-out, a deadline on the task, an idle attempt (the
    /// robot had nothing else; its doors at least idle_min_attempt_p), a chain's later goal
    /// (the floor covers the first goal only unless floor_whole_chain), or nothing.
    struct FloorAudit {
        double floor = 0.0;
        std::uint64_t goals = 0;
        /// The other goals handed out: a room without a door, or the robot already inside.
        std::uint64_t no_door = 0, inside_room = 0;
        std::uint64_t below_seen_open = 0, below_deadline = 0, below_idle_attempt = 0,
                      below_later_goal = 0, below_unexplained = 0;
    };
    [[nodiscard]] const FloorAudit& floor_audit() const { return audit_; }
    [[nodiscard]] const Counters& counters() const { return counters_; }

private:
    struct Robot;
    FleetSimulation(const world::World& world, const sim::DoorSchedule& schedule,
                    FleetOptions options);

    void request(Robot& r, domain::Timestamp now);
    void record_outcome(Robot& r, const agent::TaskOutcome& o, domain::Timestamp now);
    void audit(const services::Assignment& a, domain::Timestamp now, domain::Point2 here);
    void flush_measurements(Robot& r, domain::Timestamp now);
    void submit(const std::vector<domain::Point2>& points, int priority,
                std::optional<domain::Timestamp> deadline);

    const world::World& world_;
    const sim::DoorSchedule& schedule_;
    FleetOptions options_;
    domain::ManualClock clock_;
    domain::CostModel model_;
    std::unique_ptr<planner::Planner> planner_;
    std::unique_ptr<allocator::OpenPossibilityTable> table_;
    /// The oracle's learning table (the database's rows learn while the allocator's table
    /// holds the truth); null otherwise, when table_ is both.
    std::unique_ptr<allocator::OpenPossibilityTable> learned_;
    std::unique_ptr<prediction::SharedPredictor> predictor_;
    std::unique_ptr<allocator::Allocator> allocator_;
    std::unique_ptr<memory::MemoryTaskStore> store_;
    std::unique_ptr<memory::MemoryMeasurementStore> measurements_;
    std::unique_ptr<memory::MemoryEnvironmentStore> env_;
    std::unique_ptr<services::Dispatcher> dispatcher_;
    std::unique_ptr<services::TaskSubmission> submission_;
    std::unique_ptr<services::FleetRecorder> recorder_;
    std::vector<std::unique_ptr<Robot>> robots_;
    std::function<void(const DecisionRecord&)> hook_;
    std::function<void(const AttemptRecord&)> attempt_hook_;
    Counters counters_;
    FloorAudit audit_;
    std::uint64_t next_measurement_id_ = 1;
};

}  // namespace roomwise::whatif
