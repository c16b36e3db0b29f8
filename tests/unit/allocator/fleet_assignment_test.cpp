// The expected policy's fleet-level assignment (docs/cost-model.md, "Fleet-level assignment"):
// the min-cost assignment itself, the requester's choice, and the allocator with a fake
// estimator, lookup and explicit times.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <vector>

#include "allocator/allocator.hpp"
#include "allocator/fleet_assignment.hpp"
#include "allocator/min_cost_assignment.hpp"
#include "fakes.hpp"

namespace roomwise::allocator {
namespace {

using namespace testing;

/// The least total over every injective row -> column map, by enumeration.
double brute_force(const CostMatrix& m) {
    std::vector<std::size_t> cols(m.cols);
    std::iota(cols.begin(), cols.end(), 0);
    double best = std::numeric_limits<double>::infinity();
    do {
        double total = 0.0;
        for (std::size_t r = 0; r < m.rows; ++r) total += m.at(r, cols[r]);
        best = std::min(best, total);
    } while (std::next_permutation(cols.begin(), cols.end()));
    return best;
}

TEST(MinCostAssignmentTest, FindsTheOptimumOfSquareAndWideMatrices) {
    CostMatrix square(3, 3);
    square.values = {4, 1, 3, 2, 0, 5, 3, 2, 2};
    const auto a = min_cost_assignment(square);
    EXPECT_DOUBLE_EQ(a.total, 5.0);  // 1 + 2 + 2
    EXPECT_EQ(a.column_of_row, (std::vector<std::size_t>{1, 0, 2}));

    // Pseudo-random wide matrices with negative costs, against enumeration.
    unsigned seed = 7;
    const auto next = [&seed] {
        seed = seed * 1103515245u + 12345u;
        return static_cast<double>((seed >> 8) % 2001) - 1000.0;
    };
    for (int trial = 0; trial < 50; ++trial) {
        CostMatrix m(3, 5);
        for (auto& v : m.values) v = next();
        const auto got = min_cost_assignment(m);
        EXPECT_NEAR(got.total, brute_force(m), 1e-9) << "trial " << trial;
        auto used = got.column_of_row;
        std::sort(used.begin(), used.end());
        EXPECT_EQ(std::unique(used.begin(), used.end()), used.end()) << "distinct columns";
    }
    EXPECT_TRUE(min_cost_assignment(CostMatrix(0, 3)).column_of_row.empty());
    EXPECT_THROW((void)min_cost_assignment(CostMatrix(3, 2)), std::invalid_argument);
}

TEST(FleetChoiceTest, TheRequesterKeepsItsBestUnlessTradingSavesEnough) {
    const std::vector<double> mine{-334.0, -300.0};
    // Alone: its best.
    EXPECT_EQ(choose_for_requester(mine, {}, 30.0).chain, 0u);
    // Another robot reaches chain 0 cheaply and chain 1 badly: trading saves 59 robot s.
    const std::vector<std::vector<std::optional<double>>> other{{-93.0, 128.0}};
    const auto traded = choose_for_requester(mine, other, 30.0);
    EXPECT_EQ(traded.chain, 1u);
    EXPECT_NEAR(traded.gain_s, 59.0, 1e-9);
    ASSERT_EQ(traded.others.size(), 1u);
    EXPECT_EQ(traded.others[0], std::optional<std::size_t>(0));
    // Below the margin the requester keeps its best, and the other takes nothing it would
    // do worse than its own other work (cost 0).
    const auto kept = choose_for_requester(mine, other, 60.0);
    EXPECT_EQ(kept.chain, 0u);
    EXPECT_EQ(kept.gain_s, 0.0);
    ASSERT_EQ(kept.others.size(), 1u);
    EXPECT_FALSE(kept.others[0].has_value());
    // A robot that cannot take chain 0 changes nothing.
    const std::vector<std::vector<std::optional<double>>> cannot{{std::nullopt, -500.0}};
    EXPECT_EQ(choose_for_requester(mine, cannot, 0.0).chain, 0u);
}

constexpr domain::DoorId kDoor = 2;  // the door of room 2, at (12, 1.5)

/// Two robots, two tasks. Task 1 is in room 2 (12, 4), 20 m north of robot r1 (12, -16); task
/// 2 is in the corridor 150 m south of r1. Room 2's door is likely closed (0.3) until 10:05
/// and open (0.95) after. Robot r2 will be free at (82, 4), 70 m east of task 1 and 184 m
/// from task 2.
class FleetAssignmentTest : public ::testing::Test {
protected:
    domain::Building building = test_building();
    FakeEstimator estimator;
    FakeLookup lookup;
    domain::CostModel model;
    AllocatorConfig config;
    const Timestamp now = monday_10am();
    domain::TaskRequest r1 = request_at({12.0, -16.0});

    FleetAssignmentTest() {
        config.policy = DispatchPolicy::kExpected;
        config.expected.fleet.enabled = true;
        // The assignment's scenes are written for the ninth session's rank, under which a lone
        // r1 greedily takes the near task behind the door that opens in 5 minutes. The
        // marginal rank (the default) already leaves that task alone:
        // MarginalRankLeavesTheTaskWhoseDoorOpensSoon below.
        config.expected.marginal_rank = false;
        model.thresholds.gather_enabled = false;
        lookup.fn = [this](domain::DoorId door, Timestamp at) {
            if (door != kDoor) return 0.5;
            return at < now + 5min ? 0.3 : 0.95;
        };
    }

    domain::AllocationSnapshot snapshot() const {
        domain::AllocationSnapshot s;
        s.stations = {station(building, 0), station(building, 1)};
        for (int i = 0; i < 3; ++i) s.doors.push_back(door_state(building, i, now - 2h));
        auto in_room = execute_task(1, {12.0, 4.0}, now);
        in_room.target_room = 2;
        s.pending_execute = {in_room, execute_task(2, {12.0, -166.0}, now)};
        for (const auto& t : s.pending_execute) s.unfinished_ids.push_back(t.id);
        return s;
    }
    static domain::RobotAvailability r2_free_at(Timestamp at) {
        return domain::RobotAvailability{"r2", Point2{82.0, 4.0}, at};
    }
    Decision decide(const AllocatorConfig& c, std::vector<domain::RobotAvailability> others) const {
        AllocateOptions options;
        options.other_robots = std::move(others);
        return Allocator(building, estimator, lookup, c).decide(now, r1, snapshot(), model, options);
    }
    static domain::TaskId chosen(const Decision& d) {
        return d.offer && !d.offer->task_ids.empty() ? d.offer->task_ids.front() : 0;
    }
};

TEST_F(FleetAssignmentTest, TwoRobotsAndTwoTasksAreAssignedCrosswiseWhenThatSavesAClosedDoor) {
    // Alone, r1 takes the near task although its door is likely closed when r1 gets there
    // (10:00:17, p 0.3): going now is cheaper than waiting for 10:05.
    const auto alone = decide(config, {});
    ASSERT_EQ(alone.kind, DecisionKind::kExecute) << alone.reason;
    EXPECT_EQ(chosen(alone), 1) << alone.reason;

    // r2, free at 10:06, reaches the door at 10:07 (p 0.95): r1 takes the corridor task and
    // leaves task 1 to r2.
    const auto crosswise = decide(config, {r2_free_at(now + 6min)});
    ASSERT_EQ(crosswise.kind, DecisionKind::kExecute) << crosswise.reason;
    EXPECT_EQ(chosen(crosswise), 2) << crosswise.reason;
    EXPECT_EQ(crosswise.stats.fleet_robots, 1u);
    EXPECT_EQ(crosswise.stats.fleet_yielded, 1u);
    EXPECT_NE(crosswise.reason.find("fleet assignment"), std::string::npos) << crosswise.reason;
    // Task 1 stays a runner-up, after r1's own choice.
    ASSERT_EQ(crosswise.alternatives.size(), 1u);
    EXPECT_EQ(crosswise.alternatives.front().task_ids.front(), 1);

    // The switch off: the greedy choice, whatever the other robots.
    AllocatorConfig off = config;
    off.expected.fleet.enabled = false;
    EXPECT_EQ(chosen(decide(off, {r2_free_at(now + 6min)})), 1);
}

TEST_F(FleetAssignmentTest, MarginalRankLeavesTheTaskWhoseDoorOpensSoon) {
    // Task 1's door is likely closed at r1's arrival (p 0.3) and likely open from 10:05
    // (0.95); serving it a pass-over later saves more than serving it now, so alone, without the
    // fleet assignment, r1 takes the corridor task.
    AllocatorConfig marginal = config;
    marginal.expected.marginal_rank = true;
    marginal.expected.fleet.enabled = false;
    const auto alone = decide(marginal, {});
    ASSERT_EQ(alone.kind, DecisionKind::kExecute) << alone.reason;
    EXPECT_EQ(chosen(alone), 2) << alone.reason;
    EXPECT_EQ(chosen(decide(config, {})), 1);  // the ninth session's rank: the near task
}

TEST_F(FleetAssignmentTest, NoTradeWhenTheOtherRobotWouldAlsoFindTheDoorClosed) {
    // r2 free now reaches the door at 10:01 (p 0.3), no better than r1.
    EXPECT_EQ(chosen(decide(config, {r2_free_at(now)})), 1);
    // r2 free beyond the horizon (15 min) is not planned with.
    const auto late = decide(config, {r2_free_at(now + 20min)});
    EXPECT_EQ(chosen(late), 1);
    EXPECT_EQ(late.stats.fleet_robots, 0u);
    // The requester's own entry is ignored.
    auto self = r2_free_at(now + 6min);
    self.robot_id = r1.robot_id;
    EXPECT_EQ(chosen(decide(config, {self})), 1);
}

/// Every offer, runner-up and plan of `a` and `b` is the same.
void expect_same_decision(const Decision& a, const Decision& b) {
    EXPECT_EQ(a.kind, b.kind);
    ASSERT_EQ(a.offer.has_value(), b.offer.has_value());
    if (a.offer) {
        EXPECT_EQ(a.offer->task_ids, b.offer->task_ids);
        EXPECT_DOUBLE_EQ(a.offer->cost, b.offer->cost);
    }
    ASSERT_EQ(a.alternatives.size(), b.alternatives.size());
    for (std::size_t i = 0; i < a.alternatives.size(); ++i) {
        EXPECT_EQ(a.alternatives[i].task_ids, b.alternatives[i].task_ids);
        EXPECT_DOUBLE_EQ(a.alternatives[i].cost, b.alternatives[i].cost);
    }
    EXPECT_EQ(a.reason, b.reason);
    EXPECT_EQ(a.plans.size(), b.plans.size());
    EXPECT_EQ(a.retry_after, b.retry_after);
}

TEST_F(FleetAssignmentTest, WithOneRobotTheDecisionIsTodays) {
    // Many chains around r1 so that the K chains and the runner-ups differ.
    auto snap = snapshot();
    for (domain::TaskId id = 10; id < 30; ++id) {
        auto t = execute_task(id, {2.0 + static_cast<double>(id % 3) * 10.0, 4.0}, now - 5min,
                              2 + static_cast<int>(id % 3));
        t.target_room = static_cast<domain::RoomId>(1 + id % 3);
        snap.pending_execute.push_back(t);
        snap.unfinished_ids.push_back(id);
    }
    AllocatorConfig off = config;
    off.expected.fleet.enabled = false;
    const Allocator on_alloc(building, estimator, lookup, config);
    const Allocator off_alloc(building, estimator, lookup, off);
    const auto today = off_alloc.decide(now, r1, snap, model);
    ASSERT_EQ(today.kind, DecisionKind::kExecute);
    expect_same_decision(on_alloc.decide(now, r1, snap, model), today);
    // Only the requester itself, or robots beyond the horizon, listed: the same.
    AllocateOptions options;
    auto self = r2_free_at(now + 6min);
    self.robot_id = r1.robot_id;
    options.other_robots = {self, r2_free_at(now + 1h)};
    expect_same_decision(on_alloc.decide(now, r1, snap, model, options), today);
}

TEST_F(FleetAssignmentTest, TheThesisPolicyIgnoresTheOtherRobots) {
    AllocatorConfig thesis = config;
    thesis.policy = DispatchPolicy::kThesis;
    const Allocator alloc(building, estimator, lookup, thesis);
    AllocateOptions options;
    options.other_robots = {r2_free_at(now + 6min)};
    const auto alone = alloc.decide(now, r1, snapshot(), model);
    ASSERT_EQ(alone.kind, DecisionKind::kExecute) << alone.reason;
    EXPECT_EQ(chosen(alone), 1);  // eq. 3.2: the near task, below the threshold
    expect_same_decision(alloc.decide(now, r1, snapshot(), model, options), alone);
    EXPECT_EQ(alone.stats.fleet_robots, 0u);
}

TEST(FleetAssignmentConfigTest, IsValidated) {
    AllocatorConfig c;
    c.expected.fleet.max_chains = 0;
    EXPECT_FALSE(validate(c).ok());
    c = AllocatorConfig{};
    c.expected.fleet.min_gain_s = -1.0;
    EXPECT_FALSE(validate(c).ok());
    c = AllocatorConfig{};
    c.expected.fleet.horizon_s = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(validate(c).ok());
    EXPECT_TRUE(validate(AllocatorConfig{}).ok());
    EXPECT_FALSE(AllocatorConfig{}.expected.fleet.enabled);
}

}  // namespace
}  // namespace roomwise::allocator
