#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "robot_agent/robot_core.hpp"
#include "robot_core_fixtures.hpp"
#include "domain/time.hpp"

namespace roomwise::agent {
namespace {

using domain::Seconds;
using domain::Timestamp;
constexpr double kPi = std::numbers::pi;

using testing::config;
using testing::execute;
using testing::kT0;
using testing::run;

TEST(RobotCore, SmallTaskSucceedsInTheExpectedTimeAndDrainsPerEquation31) {
    RobotCore core(config(), {0, 0, 0}, 100.0, 1);
    Timestamp now = kT0;
    // 4 m east then 3 m north: 14 s of driving, pi/2 s of turning.
    ASSERT_TRUE(core.assign(execute({{1, {4, 3}, {}, 0}}, {{0, 0}, {4, 0}, {4, 3}}), now).ok());
    auto early = run(core, now, 14.0 + kPi / 2 - 0.2);
    EXPECT_FALSE(early.has_value()) << "not there yet";
    auto o = run(core, now, 0.5);
    ASSERT_TRUE(o.has_value());
    EXPECT_TRUE(o->succeeded);
    EXPECT_EQ(o->goals_reached, 1);
    EXPECT_EQ(o->attempt_token, 77);
    EXPECT_NEAR(core.pose().x_m, 4.0, 1e-9);
    EXPECT_NEAR(core.pose().y_m, 3.0, 1e-9);
    EXPECT_NEAR(core.battery_pct(), 100.0 - (0.05 * 7.0 + 0.02 * kPi / 2), 1e-9);
    EXPECT_FALSE(core.busy());
}

TEST(RobotCore, LargeTaskVisitsGoalsInOrder) {
    RobotCore core(config(), {0, 0, 0}, 100.0, 1);
    Timestamp now = kT0;
    // Without a path: straight lines goal to goal.
    ASSERT_TRUE(core.assign(execute({{1, {2, 0}, {}, 0}, {2, {2, 2}, {}, 0}, {3, {0, 2}, {}, 0}}), now).ok());
    EXPECT_EQ(core.current_task_id(), 1);
    run(core, now, 5.0);
    EXPECT_EQ(core.current_task_id(), 2) << "first goal reached after 4 s";
    auto o = run(core, now, 30.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_TRUE(o->succeeded);
    EXPECT_EQ(o->goals_reached, 3);
    EXPECT_EQ(o->task_ids, (std::vector<int64_t>{1, 2, 3}));
    EXPECT_NEAR(core.pose().x_m, 0.0, 1e-9);
    EXPECT_NEAR(core.pose().y_m, 2.0, 1e-9);
}

TEST(RobotCore, StuckRobotFails) {
    RobotCore core(config(), {0, 0, 0}, 100.0, 1);
    Timestamp now = kT0;
    ASSERT_TRUE(core.assign(execute({{1, {10, 0}, {}, 0}}), now).ok());
    run(core, now, 2.0);
    core.set_blocked(true);
    auto o = run(core, now, 30.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_FALSE(o->succeeded);
    EXPECT_EQ(o->description.rfind("stuck", 0), 0U) << o->description;
}

TEST(RobotCore, EmptyBatteryFails) {
    RobotCore core(config(), {0, 0, 0}, 0.1, 1);  // 0.1 % lasts 2 m
    Timestamp now = kT0;
    ASSERT_TRUE(core.assign(execute({{1, {10, 0}, {}, 0}}), now).ok());
    auto o = run(core, now, 30.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_FALSE(o->succeeded);
    EXPECT_EQ(o->description, "battery empty");
    EXPECT_NEAR(core.pose().x_m, 2.0, 1e-3);
    EXPECT_EQ(core.battery_pct(), 0.0);
}

TEST(NavigationTimer, TimesOutAfterThreeTimesTheExpectedDuration) {
    NavigationTimerConfig c;
    c.min_timeout = Seconds{10};
    NavigationTimer timer(c, kT0, Seconds{20});  // timeout 60 s
    EXPECT_EQ(timer.timeout().count(), 60.0);
    double progress = 0;
    for (int s = 1; s <= 60; ++s) {
        progress += 0.5;  // moving, never stuck
        EXPECT_FALSE(timer.check(domain::add(kT0, Seconds{s}), progress, 50.0).has_value()) << s;
    }
    auto f = timer.check(domain::add(kT0, Seconds{61}), progress + 0.5, 50.0);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->rfind("timed out", 0), 0U) << *f;
}

TEST(NavigationTimer, ChecksOnlyOncePerPeriod) {
    NavigationTimer timer({}, kT0, Seconds{5});
    EXPECT_FALSE(timer.check(domain::add(kT0, Seconds{0.5}), 0, 0.0).has_value()) << "before the first check";
    EXPECT_EQ(timer.check(domain::add(kT0, Seconds{1.0}), 0, 0.0).value_or(""), "battery empty");
}

// A room below y = 0 behind door 5, whose sensing point is at (5, 1) in the corridor.
struct DoorWorld : ::testing::Test {
    DoorWorld() : core(config(), {0, 1, 0}, 100.0, 1) {}
    void set_door(bool open) { core.set_doors({{5, {5, 1}, open, now}}); }
    RobotCore core;
    Timestamp now = kT0;
};

TEST_F(DoorWorld, ClosedDoorFailsAtTheDoor) {
    set_door(false);
    ASSERT_TRUE(core.assign(execute({{1, {5, -2}, {}, 5}}, {{0, 1}, {3, 1}, {5, 1}, {5, -2}}), now).ok());
    auto o = run(core, now, 60.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_FALSE(o->succeeded);
    EXPECT_EQ(o->description, "door closed");
    EXPECT_EQ(o->goals_reached, 0);
    EXPECT_NEAR(core.pose().x_m, 5.0, 1e-9);
    EXPECT_NEAR(core.pose().y_m, 1.0, 1e-9) << "reached the door, did not enter";
}

TEST_F(DoorWorld, ClosedDoorWithoutWaypointAtTheDoorStopsWhereThePathPassesIt) {
    set_door(false);
    // The path cuts the corner 0.3 m from the sensing point.
    ASSERT_TRUE(core.assign(execute({{1, {5, -2}, {}, 5}}, {{0, 1}, {4.7, 0.7}, {5, -2}}), now).ok());
    auto o = run(core, now, 60.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_EQ(o->description, "door closed");
    EXPECT_GT(core.pose().y_m, 0.0);
}

TEST_F(DoorWorld, OpenDoorLetsTheRobotIn) {
    set_door(true);
    ASSERT_TRUE(core.assign(execute({{1, {5, -2}, {}, 5}}, {{0, 1}, {5, 1}, {5, -2}}), now).ok());
    auto o = run(core, now, 60.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_TRUE(o->succeeded) << o->description;
}

TEST_F(DoorWorld, WithoutAPathTheRobotGoesViaTheDoor) {
    set_door(false);
    ASSERT_TRUE(core.assign(execute({{1, {8, -2}, {}, 5}}), now).ok());
    auto o = run(core, now, 60.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_EQ(o->description, "door closed");
    EXPECT_NEAR(core.pose().x_m, 5.0, 1e-9);
}

TEST_F(DoorWorld, PassingADoorMeasuresItOncePerPass) {
    set_door(true);
    ASSERT_TRUE(core.assign(execute({{1, {10, 1}, {}, 0}}), now).ok());
    auto o = run(core, now, 60.0);
    ASSERT_TRUE(o.has_value());
    auto due = core.outbox().take_due({});
    ASSERT_EQ(due.size(), 1U);
    EXPECT_EQ(due[0].observation.door_id, 5);
    EXPECT_TRUE(due[0].observation.open);
    // Driving back is another pass.
    ASSERT_TRUE(core.assign(execute({{2, {0, 1}, {}, 0}}), now).ok());
    run(core, now, 60.0);
    EXPECT_EQ(core.outbox().size(), 2U);
}

TEST_F(DoorWorld, GatherTaskMeasuresTheDoorEvenWhenClosed) {
    set_door(false);
    TaskAssignment t;
    t.task_ids = {9};
    t.kind = TaskKind::kGather;
    t.door_id = 5;
    t.goals = {{9, {5, 1}, {}, 5}};
    ASSERT_TRUE(core.assign(t, now).ok());
    auto o = run(core, now, 60.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_TRUE(o->succeeded) << o->description;
    const auto due = core.outbox().take_due({});
    ASSERT_GE(due.size(), 1U);
    EXPECT_EQ(due.back().observation.door_id, 5);
    EXPECT_FALSE(due.back().observation.open);
}

TEST_F(DoorWorld, GatherWithoutSensorReadingFails) {
    core.clear_doors();
    TaskAssignment t;
    t.task_ids = {9};
    t.kind = TaskKind::kGather;
    t.door_id = 5;
    t.goals = {{9, {5, 1}, {}, 0}};
    ASSERT_TRUE(core.assign(t, now).ok());
    auto o = run(core, now, 60.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_FALSE(o->succeeded);
    EXPECT_EQ(o->description, "no sensor reading for door 5");
}

TEST(DoorSensing, RemeasuresWhileStayingAndOnChange) {
    DoorSensing s({1.5, Seconds{60}});
    std::map<int, DoorReading> doors{{1, {1, {0, 0}, true, kT0}}};
    EXPECT_EQ(s.observe({1, 0}, kT0, doors).size(), 1U);
    EXPECT_TRUE(s.observe({1, 0}, domain::add(kT0, Seconds{30}), doors).empty());
    EXPECT_EQ(s.observe({1, 0}, domain::add(kT0, Seconds{60}), doors).size(), 1U);
    doors[1].open = false;
    const auto changed = s.observe({1, 0}, domain::add(kT0, Seconds{61}), doors);
    ASSERT_EQ(changed.size(), 1U);
    EXPECT_FALSE(changed[0].open);
    EXPECT_TRUE(s.observe({5, 0}, domain::add(kT0, Seconds{62}), doors).empty()) << "out of range";
}

TEST(DoorSensing, NumberedBroadcastsObserveExactlyWhatEveryDoorWouldGive) {
    // A robot wandering among a grid of doors in small and large steps, with broadcasts that
    // flip doors now and then: the generation overload (which checks only the doors near its
    // last full check) must give the measurements of checking every door, step by step.
    DoorSensing every({1.5, Seconds{60}});
    DoorSensing numbered({1.5, Seconds{60}});
    std::map<int, DoorReading> doors;
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 4; ++j) {
            const int id = 10 * i + j + 1;
            doors[id] = {id, {3.0 * i, 2.5 * j}, (i + j) % 2 == 0, kT0};
        }
    }
    std::uint64_t generation = 1;
    std::uint64_t lcg = 12345;
    const auto next = [&lcg] {
        lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(lcg >> 11) / static_cast<double>(1ULL << 53);
    };
    domain::Point2 p{0.0, 0.0};
    Timestamp now = kT0;
    std::size_t measured = 0;
    std::size_t fast_steps = 0;
    for (int step = 0; step < 20000; ++step) {
        const double len = step % 500 < 400 ? 0.1 * next() : 3.0 * next();  // mostly small moves
        const double dir = 2.0 * kPi * next();
        p = {std::clamp(p.x_m + len * std::cos(dir), -2.0, 17.0),
             std::clamp(p.y_m + len * std::sin(dir), -2.0, 10.0)};
        if (step % 7 == 0) now = domain::add(now, Seconds{5.0 * next()});
        if (step % 150 == 0) {  // a new broadcast
            for (auto& [id, d] : doors) {
                if (next() < 0.3) d.open = !d.open;
            }
            ++generation;
        }
        const auto want = every.observe(p, now, doors);
        const auto got = numbered.observe(p, now, doors, generation);
        ASSERT_EQ(got.size(), want.size()) << "step " << step;
        for (std::size_t k = 0; k < want.size(); ++k) {
            EXPECT_EQ(got[k].door_id, want[k].door_id) << "step " << step;
            EXPECT_EQ(got[k].open, want[k].open) << "step " << step;
            EXPECT_EQ(got[k].measured_at, want[k].measured_at) << "step " << step;
        }
        measured += want.size();
        if (step % 500 < 400) ++fast_steps;
    }
    EXPECT_GT(measured, 500U) << "the walk must pass doors often enough to test anything";
    EXPECT_GT(fast_steps, 10000U);
}

TEST(DoorSensing, ACopyKeepsItsOwnTracks) {
    // The near list of the numbered overload names doors, not another object's tracks: a copy
    // measuring a door leaves the original's tracks as they were.
    DoorSensing original({1.5, Seconds{60}});
    std::map<int, DoorReading> doors{{1, {1, {2.5, 0}, true, kT0}}, {2, {2, {30, 0}, true, kT0}}};
    EXPECT_TRUE(original.observe({0, 0}, kT0, doors, 1).empty());  // door 1 near, not in range
    DoorSensing copy = original;
    EXPECT_EQ(copy.observe({1.5, 0}, domain::add(kT0, Seconds{1}), doors, 1).size(), 1U);
    EXPECT_EQ(original.observe({1.5, 0}, domain::add(kT0, Seconds{1}), doors, 1).size(), 1U)
        << "the original enters door 1's range itself";
}

TEST(DoorSensing, NumberedBroadcastSeesADoorThatMovedUnderANewGeneration) {
    // The near list is the broadcast's: a new generation with a door elsewhere is checked anew.
    DoorSensing s({1.5, Seconds{60}});
    std::map<int, DoorReading> doors{{1, {1, {10, 0}, true, kT0}}};
    EXPECT_TRUE(s.observe({0, 0}, kT0, doors, 1).empty());
    doors[1].position = {0.5, 0};
    EXPECT_TRUE(s.observe({0, 0}, domain::add(kT0, Seconds{1}), doors, 1).empty())
        << "same generation: the caller promised the doors did not change";
    EXPECT_EQ(s.observe({0, 0}, domain::add(kT0, Seconds{2}), doors, 2).size(), 1U);
}

TEST(RobotCore, ChargingTaskTakesTheStationsBattery) {
    RobotCore core(config(), {0, 0, 0}, 8.0, 1);
    Timestamp now = kT0;
    TaskAssignment t;
    t.task_ids = {4};
    t.kind = TaskKind::kCharging;
    t.station_id = 2;
    t.charge_to_pct = 90;
    t.goals = {{4, {1, 0}, {}, 0}};
    ASSERT_TRUE(core.assign(t, now).ok());
    EXPECT_FALSE(run(core, now, 5.0).has_value());
    auto call = core.take_charge_call();
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->station_id, 2);
    EXPECT_EQ(call->charge_to_pct, 90);
    EXPECT_TRUE(core.charging());
    core.charging_progress(50);
    EXPECT_EQ(core.battery_pct(), 50);
    EXPECT_FALSE(run(core, now, 100.0).has_value()) << "no timeout while on the station";
    core.charging_progress(90);
    core.charging_finished(true, "");
    auto o = core.take_outcome();
    ASSERT_TRUE(o.has_value());
    EXPECT_TRUE(o->succeeded);
    EXPECT_EQ(core.battery_pct(), 90);
}

TEST(RobotCore, CancelFailsTheTaskWithCanceled) {
    RobotCore core(config(), {0, 0, 0}, 100.0, 1);
    Timestamp now = kT0;
    ASSERT_TRUE(core.assign(execute({{1, {10, 0}, {}, 0}, {2, {10, 5}, {}, 0}}), now).ok());
    EXPECT_FALSE(core.assign(execute({{3, {1, 1}, {}, 0}}), now).ok()) << "one task at a time";
    run(core, now, 1.0);
    EXPECT_FALSE(core.cancel({99}, "other"));
    EXPECT_TRUE(core.cancel({2}, "user"));
    auto o = core.take_outcome();
    ASSERT_TRUE(o.has_value());
    EXPECT_FALSE(o->succeeded);
    EXPECT_EQ(o->description, "canceled");
    EXPECT_FALSE(core.busy());
}

}  // namespace
}  // namespace roomwise::agent
