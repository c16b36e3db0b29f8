// domain::missed_deadline: what /metrics counts as a deadline miss (the SQL twin is checked in
// tests/integration/db/task_repository_test.cpp).
#include <gtest/gtest.h>

#include <chrono>

#include "domain/task.hpp"

namespace roomwise::domain {
namespace {

using namespace std::chrono_literals;

const Timestamp kDeadline = Timestamp{} + 1'800'000'000s;

Task with_deadline(TaskStatus status, std::optional<Timestamp> finished = std::nullopt) {
    Task t;
    t.status = status;
    t.deadline = kDeadline;
    t.finish_time = finished;
    return t;
}

TEST(MissedDeadlineTest, AnUnfinishedTaskMissesOnceItsDeadlinePassed) {
    for (auto s : {TaskStatus::kPending, TaskStatus::kRunning}) {
        EXPECT_FALSE(missed_deadline(with_deadline(s), kDeadline - 1s));
        EXPECT_FALSE(missed_deadline(with_deadline(s), kDeadline));
        EXPECT_TRUE(missed_deadline(with_deadline(s), kDeadline + 1s));
    }
}

TEST(MissedDeadlineTest, AFinishedTaskMissesWhenItFinishedAfterItsDeadline) {
    const auto late = with_deadline(TaskStatus::kRanToCompletion, kDeadline + 5min);
    EXPECT_TRUE(missed_deadline(late, kDeadline + 1h));
    const auto on_time = with_deadline(TaskStatus::kRanToCompletion, kDeadline - 5min);
    EXPECT_FALSE(missed_deadline(on_time, kDeadline + 1h));
    // Canceled after the deadline had passed: it was not done by then.
    EXPECT_TRUE(missed_deadline(with_deadline(TaskStatus::kCanceled, kDeadline + 1s), kDeadline + 1h));
    EXPECT_FALSE(missed_deadline(with_deadline(TaskStatus::kCanceled, kDeadline - 1s), kDeadline + 1h));
}

TEST(MissedDeadlineTest, ATaskWithoutADeadlineNeverMisses) {
    Task t;
    t.status = TaskStatus::kPending;
    EXPECT_FALSE(missed_deadline(t, kDeadline + 24h));
}

}  // namespace
}  // namespace roomwise::domain
