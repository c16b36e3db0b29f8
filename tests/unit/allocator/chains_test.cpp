#include "allocator/chains.hpp"

#include <gtest/gtest.h>

#include "fakes.hpp"

namespace roomwise::allocator {
namespace {

using namespace testing;

std::vector<std::vector<domain::TaskId>> ids(const ChainSet& cs,
                                             const std::vector<domain::Task>& tasks) {
    std::vector<std::vector<domain::TaskId>> out;
    for (std::size_t c = 0; c < cs.size(); ++c) {
        auto& v = out.emplace_back();
        for (std::size_t i : cs.chain(c)) v.push_back(tasks[i].id);
    }
    return out;
}

TEST(FormChains, LinksDependentsInOrderRegardlessOfInputOrder) {
    const auto now = monday_10am();
    std::vector<domain::Task> t{execute_task(3, {3, 0}, now, 2, 2), execute_task(1, {1, 0}, now),
                                execute_task(2, {2, 0}, now, 2, 1)};
    const auto cs = form_chains(now, t, std::vector<domain::TaskId>{1, 2, 3});
    EXPECT_EQ(ids(cs, t), (std::vector<std::vector<domain::TaskId>>{{1, 2, 3}}));
    EXPECT_EQ(cs.ineligible, 0u);
}

TEST(FormChains, FinishedPrerequisiteMakesARoot) {
    const auto now = monday_10am();
    // 7 depends on 5, which is not unfinished any more (RanToCompletion).
    std::vector<domain::Task> t{execute_task(7, {1, 0}, now, 2, 5)};
    const auto cs = form_chains(now, t, std::vector<domain::TaskId>{7});
    EXPECT_EQ(ids(cs, t), (std::vector<std::vector<domain::TaskId>>{{7}}));
}

TEST(FormChains, PrerequisiteHeldElsewhereIsNotEligible) {
    const auto now = monday_10am();
    // 9 is Running on another robot: unfinished but not pending. 10 waits on 9, 11 on 10.
    std::vector<domain::Task> t{execute_task(10, {1, 0}, now, 2, 9),
                                execute_task(11, {2, 0}, now, 2, 10)};
    const auto cs = form_chains(now, t, std::vector<domain::TaskId>{9, 10, 11});
    EXPECT_EQ(cs.size(), 0u);
    EXPECT_EQ(cs.ineligible, 2u);
}

TEST(FormChains, EarliestStartInTheFutureEndsTheChain) {
    const auto now = monday_10am();
    auto a = execute_task(1, {1, 0}, now);
    auto b = execute_task(2, {2, 0}, now, 2, 1);
    b.earliest_start = now + 1h;
    auto c = execute_task(3, {3, 0}, now);
    c.earliest_start = now + 10min;
    auto d = execute_task(4, {4, 0}, now);
    d.earliest_start = now;  // not later than now: startable
    std::vector<domain::Task> t{a, b, c, d};
    const auto cs = form_chains(now, t, std::vector<domain::TaskId>{1, 2, 3, 4});
    EXPECT_EQ(ids(cs, t), (std::vector<std::vector<domain::TaskId>>{{1}, {4}}));
    EXPECT_EQ(cs.ineligible, 2u);
    ASSERT_TRUE(cs.next_earliest_start);
    EXPECT_EQ(*cs.next_earliest_start, now + 10min);
}

TEST(FormChains, BranchEndsTheChainAtTheSharedPrefix) {
    const auto now = monday_10am();
    std::vector<domain::Task> t{execute_task(1, {1, 0}, now), execute_task(2, {2, 0}, now, 2, 1),
                                execute_task(3, {3, 0}, now, 2, 2),
                                execute_task(4, {4, 0}, now, 2, 2)};
    const auto cs = form_chains(now, t, std::vector<domain::TaskId>{1, 2, 3, 4});
    EXPECT_EQ(ids(cs, t), (std::vector<std::vector<domain::TaskId>>{{1, 2}}));
    EXPECT_EQ(cs.ineligible, 2u);
}

TEST(FormChains, IgnoresNonPendingAndCyclesAndExcluded) {
    const auto now = monday_10am();
    auto running = execute_task(1, {1, 0}, now);
    running.status = domain::TaskStatus::kRunning;
    std::vector<domain::Task> t{running,
                                execute_task(2, {2, 0}, now, 2, 3),
                                execute_task(3, {3, 0}, now, 2, 2),
                                execute_task(4, {4, 0}, now),
                                execute_task(5, {5, 0}, now, 2, 4),
                                execute_task(6, {6, 0}, now, 2, 6)};
    const auto cs = form_chains(now, t, std::vector<domain::TaskId>{1, 2, 3, 4, 5, 6}, {5});
    EXPECT_EQ(ids(cs, t), (std::vector<std::vector<domain::TaskId>>{{4}}));
}

}  // namespace
}  // namespace roomwise::allocator
