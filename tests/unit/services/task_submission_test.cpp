// TaskSubmission's deadline rules over the in-memory store and a manual clock.
#include "services/task_submission.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "memory/memory_task_store.hpp"
#include "service_fakes.hpp"

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

class TaskSubmissionDeadlineTest : public ::testing::Test {
protected:
    TaskSubmissionDeadlineTest() {
        // 20 m x 4 m, all free: every point inside is a valid target.
        world.grid = domain::OccupancyGrid(
            200, 40, 0.1, {0.0, 0.0}, std::vector<domain::CellState>(200 * 40, domain::CellState::kFree));
        world.building = testing::corridor();
    }

    world::World world;
    testing::FakePlanner planner;
    domain::ManualClock clock{domain::Timestamp{} + 1'800'000'000s};
    memory::MemoryTaskStore store{testing::corridor()};
    TaskSubmission submission{store, world, planner, clock};

    ExecuteRequest request(std::optional<domain::Timestamp> deadline) const {
        ExecuteRequest r;
        r.target = {5.0, 2.0};
        r.priority = 3;
        r.deadline = deadline;
        return r;
    }
};

TEST_F(TaskSubmissionDeadlineTest, ADeadlineIsStoredOnTheTaskAndEveryTaskOfAChain) {
    auto t = submission.submit(request(clock.now() + 30min));
    ASSERT_TRUE(t.ok()) << t.status();
    EXPECT_EQ(t->deadline, clock.now() + 30min);
    EXPECT_EQ(store.get(t->id)->deadline, clock.now() + 30min);

    const std::vector<domain::Point2> points{{3.0, 2.0}, {8.0, 2.0}};
    auto chain = submission.submit_chain(points, 3, std::nullopt, "chain", clock.now() + 1h);
    ASSERT_TRUE(chain.ok()) << chain.status();
    for (const auto& c : *chain) EXPECT_EQ(c.deadline, clock.now() + 1h);

    auto none = submission.submit(request(std::nullopt));
    ASSERT_TRUE(none.ok()) << none.status();
    EXPECT_EQ(none->deadline, std::nullopt);
}

TEST_F(TaskSubmissionDeadlineTest, ADeadlineInThePastOrBeforeTheEarliestStartIsRejected) {
    auto past = submission.submit(request(clock.now() - 1s));
    EXPECT_TRUE(absl::IsInvalidArgument(past.status())) << past.status();
    EXPECT_THAT(std::string(past.status().message()), HasSubstr("deadline"));
    EXPECT_THAT(std::string(past.status().message()), HasSubstr("in the past"));

    auto r = request(clock.now() + 10min);
    r.earliest_start = clock.now() + 20min;
    auto before = submission.submit(r);
    EXPECT_TRUE(absl::IsInvalidArgument(before.status())) << before.status();
    EXPECT_THAT(std::string(before.status().message()), HasSubstr("before earliest_start"));

    const std::vector<domain::Point2> points{{3.0, 2.0}, {8.0, 2.0}};
    auto chain = submission.submit_chain(points, 3, std::nullopt, "chain", clock.now() - 1min);
    EXPECT_TRUE(absl::IsInvalidArgument(chain.status())) << chain.status();
    EXPECT_THAT(std::string(chain.status().message()), HasSubstr("deadline"));
    EXPECT_TRUE(store.load_snapshot().pending_execute.empty());  // nothing stored

    // Exactly now is still allowed (it will be a miss unless done at once).
    EXPECT_TRUE(submission.submit(request(clock.now())).ok());
}

}  // namespace
}  // namespace roomwise::services
