#include "services/plan_board.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;
using domain::TaskStatus;

domain::Timestamp at(std::chrono::seconds s) { return domain::Timestamp{} + 1'800'000'000s + s; }

domain::Task pending(domain::TaskId id) {
    domain::Task t;
    t.id = id;
    t.status = TaskStatus::kPending;
    return t;
}

allocator::TaskPlan plan(domain::TaskId id, std::chrono::seconds start, double p, bool deferred) {
    return {id, at(start), at(start + 60s), p, deferred};
}

TEST(PlanBoardTest, ATasksNewestPlanReplacesItsOlderOne) {
    PlanBoard board;
    const std::vector<domain::Task> tasks{pending(1), pending(2)};
    board.post(at(0s), std::vector{plan(1, 600s, 0.9, true), plan(2, 0s, 0.5, false)}, tasks);
    board.post(at(10s), std::vector{plan(1, 10s, 0.7, false)}, tasks);
    const auto one = board.plan_for(tasks[0]);
    ASSERT_TRUE(one);
    EXPECT_EQ(one->planned_at, at(10s));
    EXPECT_EQ(one->plan.planned_start, at(10s));
    EXPECT_EQ(one->plan.eta, at(70s));
    EXPECT_DOUBLE_EQ(one->plan.p_success, 0.7);
    EXPECT_FALSE(one->plan.deferred);
    // A task the newer decision did not cost keeps its plan.
    const auto two = board.plan_for(tasks[1]);
    ASSERT_TRUE(two);
    EXPECT_EQ(two->planned_at, at(0s));
    EXPECT_EQ(board.size(), 2u);
}

TEST(PlanBoardTest, ATaskThatLeftPendingShowsNoPlanAndIsDropped) {
    PlanBoard board;
    board.post(at(0s), std::vector{plan(1, 0s, 0.9, false), plan(2, 300s, 0.8, true)},
               std::vector{pending(1), pending(2)});
    // Claimed: the dispatcher forgets it at once.
    board.forget(std::vector<domain::TaskId>{1});
    EXPECT_FALSE(board.plan_for(pending(1)));
    // Read as running (a stale snapshot may have posted it again): not shown.
    board.post(at(1s), std::vector{plan(1, 0s, 0.9, false)}, std::vector{pending(1), pending(2)});
    auto running = pending(1);
    running.status = TaskStatus::kRunning;
    EXPECT_FALSE(board.plan_for(running));
    // The next snapshot no longer holds task 1 (or 2): both plans go.
    board.post(at(2s), {}, std::vector{pending(3)});
    EXPECT_EQ(board.size(), 0u);
    EXPECT_FALSE(board.plan_for(pending(2)));
}

TEST(PlanBoardTest, NoPlanForATaskNoDecisionPlanned) {
    PlanBoard board;
    EXPECT_FALSE(board.plan_for(pending(7)));
    board.post(at(0s), {}, std::vector{pending(7)});  // the thesis policy plans nothing
    EXPECT_FALSE(board.plan_for(pending(7)));
    EXPECT_EQ(board.size(), 0u);
}

}  // namespace
}  // namespace roomwise::services
