// roomwise-whatif's engine (docs/evaluation.md, "Fast engine"): determinism, the accounting of
// a small run, and that its decisions are the server's for the same snapshot.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "allocator/allocator.hpp"
#include "app/config.hpp"
#include "planner/planner.hpp"
#include "whatif/fleet_simulation.hpp"
#include "whatif/scenario.hpp"
#include "whatif/strategy.hpp"
#include "world/world.hpp"

namespace roomwise::whatif {
namespace {

const std::string kOffice = std::string(ROOMWISE_SOURCE_DIR) + "/simulator/worlds/office/";

struct Office {
    Office() {
        auto w = world::load_world(kOffice + "building.yaml");
        EXPECT_TRUE(w.ok()) << w.status();
        world = std::move(*w);
        std::ifstream in(kOffice + "door_schedule.yaml");
        std::stringstream s;
        s << in.rdbuf();
        auto sch = sim::DoorSchedule::parse(s.str());
        EXPECT_TRUE(sch.ok()) << sch.status();
        schedule = std::move(*sch);
    }
    world::World world;
    sim::DoorSchedule schedule;
};

Office& office() {
    static Office o;
    return o;
}

/// Monday 2027-01-04 08:00 UTC.
domain::Timestamp monday_morning() {
    using namespace std::chrono;
    return domain::Timestamp(sys_days{year{2027} / January / 4} + hours{8});
}

FleetOptions small(const std::string& strategy = "aware", int seed = 1) {
    FleetOptions o;
    o.robots = 3;
    o.day_hours = 1.5;
    o.rate_per_hour = 60;
    o.seed = seed;
    o.strategy = strategy;
    return o;
}

std::unique_ptr<FleetSimulation> make(const FleetOptions& o) {
    auto sim = FleetSimulation::create(office().world, office().schedule, o);
    EXPECT_TRUE(sim.ok()) << sim.status();
    return sim.ok() ? std::move(*sim) : nullptr;
}

std::string fingerprint(const FleetSimulation& sim) {
    std::ostringstream out;
    for (const auto& t : sim.store().all_tasks()) {
        out << t.id << ' ' << static_cast<int>(t.type) << ' ' << static_cast<int>(t.status) << ' '
            << t.robot_id.value_or("-") << ' ' << t.attempts << ' '
            << t.created_at.time_since_epoch().count() << ' '
            << (t.finish_time ? t.finish_time->time_since_epoch().count() : 0) << ' '
            << (t.odometry ? t.odometry->distance_m : -1.0) << '\n';
    }
    return out.str();
}

/// Runs one day of `o` in a child process and returns its tasks' fingerprint and metrics. A
/// fresh process per run, as roomwise-whatif runs them: the planner's trajectory smoothing draws
/// from OMPL's process-wide random sequence (docs/planner.md, "Determinism").
std::string run_in_child(const FleetOptions& o) {
    int fds[2];
    if (pipe(fds) != 0) return "pipe failed";
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        std::string out = "create failed";
        if (auto sim = FleetSimulation::create(office().world, office().schedule, o); sim.ok()) {
            (*sim)->run_day(1, monday_morning());
            eval::RunInfo run;
            run.robots = o.robots;
            run.hours = o.day_hours;
            out = fingerprint(**sim) + eval::run_metrics((*sim)->task_records(), run).dump();
        }
        for (std::size_t off = 0; off < out.size();) {
            const auto n = write(fds[1], out.data() + off, out.size() - off);
            if (n <= 0) break;
            off += static_cast<std::size_t>(n);
        }
        close(fds[1]);
        _exit(0);
    }
    close(fds[1]);
    std::string got;
    char buf[65536];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    return got;
}

TEST(WhatifEngine, SameSeedSameResultsOtherSeedOtherResults) {
    const auto a = run_in_child(small("aware", 1));
    const auto b = run_in_child(small("aware", 1));
    const auto c = run_in_child(small("aware", 2));
    EXPECT_GT(a.size(), 1000u);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
}

TEST(WhatifEngine, SmallRunCompletesTasksWithConsistentAccounting) {
    auto sim = make(small());
    ASSERT_TRUE(sim);
    const auto start = monday_morning();
    sim->run_day(1, start);
    const auto end = start + std::chrono::minutes(90);
    long execute = 0, completed = 0, attempts = 0;
    std::map<std::string, std::set<std::int64_t>> held;  // robot -> attempt tokens it runs
    for (const auto& t : sim->store().all_tasks()) {
        EXPECT_GE(t.created_at, start);
        EXPECT_LE(t.created_at, end);
        if (t.type != domain::TaskType::kExecute) continue;
        ++execute;
        attempts += t.attempts;
        if (t.status == domain::TaskStatus::kRunning) held[t.robot_id.value_or("")].insert(t.attempt_token);
        if (t.status != domain::TaskStatus::kRanToCompletion) continue;
        ++completed;
        // A completed task was started and finished inside the day, by a robot, after driving.
        ASSERT_TRUE(t.start_time && t.finish_time && t.robot_id);
        EXPECT_LE(*t.start_time, *t.finish_time);
        EXPECT_LE(*t.finish_time, end);
        ASSERT_TRUE(t.odometry);
        EXPECT_GT(t.odometry->distance_m, 0.0);
        EXPECT_GT(t.odometry->energy_pct, 0.0);
    }
    // About 90 submissions (60 per hour, a fifth of them chains of 2-4 tasks).
    EXPECT_GT(execute, 50);
    EXPECT_GT(completed, 20);
    // At the end every robot holds at most one assignment (one attempt token, a chain's tasks
    // share it), and only the fleet's robots hold tasks.
    EXPECT_LE(held.size(), 3u);
    for (const auto& [robot, tokens] : held) {
        EXPECT_NE(robot, "");
        EXPECT_EQ(tokens.size(), 1u) << robot;
    }
    const auto& c = sim->counters();
    EXPECT_GT(c.submissions, 40u);
    EXPECT_GT(c.measurements, 0u);
    EXPECT_GE(c.requests, c.assignments);

    eval::RunInfo run;
    run.robots = 3;
    run.hours = 1.5;
    run.day_hours = 1.5;
    run.day_starts = {std::chrono::duration<double>(start.time_since_epoch()).count()};
    const auto m = eval::run_metrics(sim->task_records(), run);
    EXPECT_EQ(m["execute_submitted"].get<long>(), execute);
    EXPECT_EQ(m["execute_completed"].get<long>(), completed);
    EXPECT_EQ(m["failed_trips"].get<long>(), attempts);
    EXPECT_EQ(m["completed_with_odometry"].get<long>(), completed);
    EXPECT_GT(m["fleet_distance_m"].get<double>(), 0.0);
    EXPECT_GE(m["first_attempt_success"].get<double>(), 0.0);
    EXPECT_LE(m["first_attempt_success"].get<double>(), 1.0);
    // The robots' measurements taught the table something about Monday's morning slots.
    const auto learning = eval::learning_metrics(sim->truth(), sim->possibility_slots(), 1);
    EXPECT_GT(learning["measured_working_slots"].get<long>(), 0);
}

TEST(WhatifEngine, TheLearningCurveScoresTheActiveModel) {
    // Monday's measurements leave the table's Tuesday slots at their prior; the pooled model
    // carries Monday's profile over to Tuesday, and the learning curve must show the model.
    for (const std::string predictor : {"table", "pooled"}) {
        auto o = small();
        o.server.predictor = predictor;
        auto sim = make(o);
        ASSERT_TRUE(sim);
        sim->run_day(1, monday_morning());
        long tuesday_moved = 0;
        for (const auto& s : sim->possibility_slots()) {
            if (s.weekday == 2 && s.hour >= 8 && s.hour < 10 &&
                std::abs(s.possibility - s.init_possibility) > 0.05) {
                ++tuesday_moved;
            }
        }
        if (predictor == "table") {
            EXPECT_EQ(tuesday_moved, 0);
        } else {
            EXPECT_GT(tuesday_moved, 0);
        }
    }
}

TEST(WhatifEngine, TheExpectedPolicySendsNoRobotBelowTheAttemptFloor) {
    // The audit counts, for each execute goal behind a door, the active lookup's probability
    // at the expected arrival. The expected policy's floor leaves none below it that neither a
    // fresh open observation nor a deadline explains; the thesis policy, which has no floor,
    // sends robots there, so the audit can see a violation.
    for (const auto policy : {allocator::DispatchPolicy::kExpected, allocator::DispatchPolicy::kThesis}) {
        auto o = small();
        o.server.dispatch_policy = policy;
        o.day_hours = 3;
        auto sim = make(o);
        ASSERT_TRUE(sim);
        sim->run_day(1, monday_morning());
        const auto& audit = sim->floor_audit();
        EXPECT_GT(audit.goals, 50u);
        EXPECT_DOUBLE_EQ(audit.floor, 0.1);
        if (policy == allocator::DispatchPolicy::kExpected) {
            EXPECT_EQ(audit.below_unexplained, 0u);
        } else {
            EXPECT_GT(audit.below_unexplained, 0u);
        }
    }
}

/// The server's allocator as roomwise-server builds it from its default configuration
/// (app/server_app.cpp: PlannerConfig from the config, the building's robot radius), built here
/// independently of the engine.
struct ServerDecision {
    explicit ServerDecision(const domain::OpenPossibilityLookup& lookup) {
        const app::Config config;
        planner::PlannerConfig pc;
        pc.robot_radius_m = office().world.robot.radius_m.value_or(config.robot_radius_m);
        pc.speed_mps = config.robot_speed_mps;
        pc.turn_rate_radps = config.robot_turn_rate_radps;
        pc.battery = {config.battery_w_position, config.battery_w_angle};
        pc.seed = config.planner_seed;
        planner = std::make_unique<planner::Planner>(office().world, pc);
        allocator = std::make_unique<allocator::Allocator>(office().world.building, *planner, lookup,
                                                           app::allocator_config(config));
    }
    std::unique_ptr<planner::Planner> planner;
    std::unique_ptr<allocator::Allocator> allocator;
};

struct Comparison {
    int compared = 0, handed_out = 0, mismatched = 0;
    std::string first_mismatch;
};

/// For every task request of a run of `strategy`, what the server's allocator chooses given the
/// same snapshot, request, time and `server_weights`, against what the engine's Dispatcher
/// handed out (kind, cost, goals, tasks).
Comparison compare_with_server(const std::string& strategy, const domain::CostModel& server_weights) {
    Comparison c;
    auto sim = make(small(strategy));
    if (!sim) return c;
    ServerDecision server(sim->lookup());
    sim->on_decision([&](const DecisionRecord& d) {
        const auto decision =
            server.allocator->decide(d.now, d.request, d.snapshot, server_weights, {});
        ++c.compared;
        std::ostringstream why;
        const bool server_idle = decision.kind == allocator::DecisionKind::kIdle || !decision.offer;
        if (server_idle || d.assignment.kind == allocator::DecisionKind::kIdle) {
            if (server_idle != (d.assignment.kind == allocator::DecisionKind::kIdle)) {
                why << "one side idle";
            }
        } else {
            ++c.handed_out;
            std::vector<domain::TaskId> ids;
            for (const auto& t : d.assignment.tasks) ids.push_back(t.id);
            std::vector<domain::TargetId> targets, server_targets;
            for (const auto& g : d.assignment.goals) targets.push_back(g.target_id);
            for (const auto& g : decision.offer->goals) server_targets.push_back(g.target_id);
            if (d.assignment.kind != decision.kind) why << "kind differs; ";
            if (d.assignment.cost != decision.offer->cost) {
                why << "cost " << d.assignment.cost << " vs " << decision.offer->cost << "; ";
            }
            if (targets != server_targets) why << "goals differ; ";
            if (decision.offer->type == domain::TaskType::kExecute && ids != decision.offer->task_ids) {
                why << "tasks differ";
            }
        }
        if (!why.str().empty()) {
            if (c.mismatched++ == 0) {
                c.first_mismatch = "request " + std::to_string(c.compared) + " of " +
                                   d.request.robot_id + ": " + why.str();
            }
        }
    });
    sim->run_day(1, monday_morning());
    return c;
}

TEST(WhatifFaithfulness, AwareDecisionsAreTheServersDefaultWeights) {
    // roomwise-eval's aware: the server's weights as stored (no row: domain::CostModel{}).
    const auto c = compare_with_server("aware", domain::CostModel{});
    EXPECT_GT(c.compared, 30);
    EXPECT_GT(c.handed_out, 20);
    EXPECT_EQ(c.mismatched, 0) << c.first_mismatch;
}

TEST(WhatifFaithfulness, BlindDecisionsAreTheServersWithRoomwiseEvalsBlindWeights) {
    // roomwise-eval's blind edits the server's weights: both possibility weights 0, no gathering.
    domain::CostModel blind;
    blind.execute.possibility = 0;
    blind.door.possibility = 0;
    blind.thresholds.gather_enabled = false;
    const auto c = compare_with_server("blind", blind);
    EXPECT_GT(c.compared, 30);
    EXPECT_GT(c.handed_out, 20);
    EXPECT_EQ(c.mismatched, 0) << c.first_mismatch;
}

TEST(WhatifFaithfulness, TheComparisonSeesOtherWeights) {
    // The check above is not vacuous: blind's decisions are not the server's with aware weights.
    const auto c = compare_with_server("blind", domain::CostModel{});
    EXPECT_GT(c.handed_out, 20);
    EXPECT_GT(c.mismatched, 0);
}

TEST(WhatifStrategy, WeightsAsRoomwiseEvalSetsThem) {
    const domain::CostModel d;
    EXPECT_EQ(weights_for("aware", d)->execute.possibility, d.execute.possibility);
    EXPECT_EQ(weights_for("oracle", d)->thresholds.gather_enabled, true);
    const auto nearest = *weights_for("nearest", d);
    EXPECT_EQ(nearest.execute.waiting, 0);
    EXPECT_EQ(nearest.execute.threshold, 1000000);
    EXPECT_FALSE(nearest.thresholds.gather_enabled);
    EXPECT_EQ(weights_for("sweep-p20", d)->execute.possibility, 20);
    EXPECT_TRUE(weights_for("sweep-p20", d)->thresholds.gather_enabled);
    EXPECT_FALSE(weights_for("sweep-px", d).ok());
    EXPECT_FALSE(weights_for("cheapest", d).ok());
}

/// The metrics document at the end of run_in_child's output.
nlohmann::json metrics_of(const std::string& run) {
    const auto at = run.rfind("\n{");
    return at == std::string::npos ? nlohmann::json::object()
                                   : nlohmann::json::parse(run.substr(at + 1));
}

// issue 18's true upper bound: the state-oracle knows every door's state (a contact sensor on
// each door reports at every broadcast, through the fixed-sensor path) and so fails hardly any
// trip; aware, which sees doors only when its robots pass them, fails more.
TEST(WhatifStrategy, TheStateOracleKnowsEveryDoorAndFailsFewerTrips) {
    EXPECT_EQ(weights_for("state-oracle", domain::CostModel{})->execute.possibility,
              domain::CostModel{}.execute.possibility);
    auto o = small("state-oracle");
    o.server.dispatch_policy = allocator::DispatchPolicy::kExpected;
    const auto sensed = metrics_of(run_in_child(o));
    o.strategy = "aware";
    const auto aware = metrics_of(run_in_child(o));
    ASSERT_TRUE(sensed.contains("first_attempt_success")) << sensed.dump();
    ASSERT_TRUE(aware.contains("first_attempt_success")) << aware.dump();
    EXPECT_GT(sensed["execute_completed"].get<long>(), 20);
    EXPECT_GE(sensed["first_attempt_success"].get<double>(), 0.9) << sensed.dump();
    EXPECT_GT(sensed["first_attempt_success"].get<double>(),
              aware["first_attempt_success"].get<double>());
    EXPECT_LT(sensed["failed_trips"].get<long>(), aware["failed_trips"].get<long>());
}

TEST(WhatifEngine, RefusesWhatTheServerRefuses) {
    auto o = small("oracle");
    o.server.predictor = "auto";
    EXPECT_FALSE(FleetSimulation::create(office().world, office().schedule, o).ok());
    o = small();
    o.server.predictor = "no-such-model";
    EXPECT_FALSE(FleetSimulation::create(office().world, office().schedule, o).ok());
    o = small();
    o.deadline_fraction = 1.5;
    EXPECT_FALSE(FleetSimulation::create(office().world, office().schedule, o).ok());
    o = small();
    o.deadline_min = 0;
    EXPECT_FALSE(FleetSimulation::create(office().world, office().schedule, o).ok());
}

TEST(WhatifEngine, TheFleetAssignmentReachesTheDispatcherAndTheThesisPolicyIgnoresIt) {
    // The server's --fleet-assignment changes the expected policy's decisions in the engine
    // (its dispatcher keeps the fleet board), and none of the thesis policy's.
    auto off = small();
    auto on = off;
    on.server.fleet_assignment = true;
    const auto a = run_in_child(off);
    EXPECT_GT(a.size(), 1000u);
    EXPECT_NE(a, run_in_child(on));
    // Some requests gave their own best chain to a robot soon free (the reason says so).
    auto sim = make(on);
    ASSERT_TRUE(sim);
    long decisions = 0;
    long yielded = 0;
    sim->on_decision([&](const DecisionRecord& r) {
        ++decisions;
        if (r.assignment.explanation.find("fleet assignment") != std::string::npos) ++yielded;
    });
    sim->run_day(1, monday_morning());
    EXPECT_GT(yielded, 0) << "of " << decisions << " decisions";
    EXPECT_LT(yielded, decisions);
    std::cout << "fleet assignment: " << yielded << " of " << decisions
              << " decisions gave the requester's best chain to another robot\n";
    auto thesis_off = small();
    thesis_off.server.dispatch_policy = allocator::DispatchPolicy::kThesis;
    auto thesis_on = thesis_off;
    thesis_on.server.fleet_assignment = true;
    EXPECT_EQ(run_in_child(thesis_off), run_in_child(thesis_on));
}

TEST(WhatifEngine, DeadlinesChangeNothingTheThesisPolicyDecidesAndAreCounted) {
    // The thesis policy ignores deadlines: the same tasks, decisions and outcomes with and
    // without them (the default, 0, gives none); the results document counts them.
    auto without = small();
    without.server.dispatch_policy = allocator::DispatchPolicy::kThesis;  // not the default
    auto with = without;
    with.deadline_fraction = 0.5;
    with.deadline_min = 15;
    const auto a = run_in_child(without);
    const auto b = run_in_child(with);
    const auto split = [](const std::string& s) {
        const auto brace = s.find('{');
        return std::make_pair(s.substr(0, brace),
                              brace == std::string::npos ? nlohmann::json{}
                                                         : nlohmann::json::parse(s.substr(brace)));
    };
    const auto [tasks_a, metrics_a] = split(a);
    const auto [tasks_b, metrics_b] = split(b);
    EXPECT_GT(tasks_a.size(), 1000u);
    EXPECT_EQ(tasks_a, tasks_b);
    EXPECT_EQ(metrics_a["deadline_tasks"].get<long>(), 0);
    EXPECT_EQ(metrics_a["deadline_misses"].get<long>(), 0);
    const long n = metrics_b["deadline_tasks"].get<long>();
    EXPECT_GT(n, 10);
    EXPECT_LT(n, metrics_b["execute_submitted"].get<long>());
    EXPECT_GE(metrics_b["deadline_misses"].get<long>(), 0);
    EXPECT_LE(metrics_b["deadline_misses"].get<long>(), n);
    EXPECT_EQ(metrics_a["failed_trips"], metrics_b["failed_trips"]);

    // In the store: 15 minutes after the arrival, at most 15 minutes after the task was stored.
    auto sim = make(with);
    ASSERT_TRUE(sim);
    sim->run_day(1, monday_morning());
    long seen = 0;
    for (const auto& t : sim->store().all_tasks()) {
        if (!t.deadline) continue;
        ++seen;
        EXPECT_GT(*t.deadline, t.created_at);
        EXPECT_LE(*t.deadline, t.created_at + std::chrono::minutes(15));
    }
    EXPECT_GT(seen, 10);
}


TEST(Scenario, RemovingAStationLeavesTheOthers) {
    domain::Building b = office().world.building;
    ASSERT_EQ(b.stations.size(), 3u);
    ASSERT_TRUE(remove_stations(b, {2}).ok());
    ASSERT_EQ(b.stations.size(), 2u);
    EXPECT_EQ(b.stations[0].id, 1);
    EXPECT_EQ(b.stations[1].id, 3);
    EXPECT_TRUE(remove_stations(b, {}).ok());
    EXPECT_EQ(b.stations.size(), 2u);
}

TEST(Scenario, RefusesUnknownRepeatedOrEveryStation) {
    for (const std::vector<int>& ids : {std::vector<int>{9}, std::vector<int>{1, 1},
                                        std::vector<int>{1, 2, 3}}) {
        domain::Building b = office().world.building;
        const auto s = remove_stations(b, ids);
        EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << ids.size();
        EXPECT_EQ(b.stations.size(), 3u) << "changed the building on an error";
    }
}

TEST(Scenario, NoRobotChargesAtARemovedStation) {
    // Robots that charge after a little driving (threshold 99 %), with and without station 1
    // (the west one, nearest half of the corridor's start slots): with it some charge there, so
    // the check below can fail; without it none does, and they still charge elsewhere.
    const auto charging_targets = [](const world::World& w) {
        FleetOptions o = small();
        o.weights.thresholds.charging_battery_pct = 99.0;
        auto sim = FleetSimulation::create(w, office().schedule, o);
        EXPECT_TRUE(sim.ok()) << sim.status();
        std::map<int, int> at;
        if (!sim.ok()) return at;
        (*sim)->run_day(1, monday_morning());
        for (const auto& t : (*sim)->store().all_tasks()) {
            if (t.type == domain::TaskType::kCharging) ++at[static_cast<int>(t.target_id)];
        }
        return at;
    };
    const auto with_all = charging_targets(office().world);
    ASSERT_GT(with_all.count(1), 0u) << "no robot charged at station 1 even with it";
    world::World without = office().world;
    ASSERT_TRUE(remove_stations(without.building, {1}).ok());
    const auto with_two = charging_targets(without);
    EXPECT_EQ(with_two.count(1), 0u);
    int elsewhere = 0;
    for (const auto& [id, n] : with_two) elsewhere += n;
    EXPECT_GT(elsewhere, 0);
}

}  // namespace
}  // namespace roomwise::whatif
