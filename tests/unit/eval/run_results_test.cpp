// eval::run_metrics's deadline accounting (docs/evaluation.md): a task finished after its
// deadline, or unfinished when the run ended with its deadline passed, is a miss.
#include "eval_results/run_results.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace roomwise::eval {
namespace {

TaskRecord execute(double created, std::optional<double> finish, std::optional<double> deadline) {
    TaskRecord t;
    t.created_s = created;
    t.completed = finish.has_value();
    if (finish) {
        t.start_s = created + 10;
        t.finish_s = *finish;
    }
    t.deadline_s = deadline;
    return t;
}

RunInfo one_day() {
    RunInfo run;
    run.robots = 1;
    run.hours = 10;
    run.day_starts = {1000.0};
    run.day_hours = 10;  // ends at 1000 + 36000
    return run;
}

TEST(RunMetricsDeadlines, LateAndUnfinishedPastTheirDeadlineAreMisses) {
    const std::vector<TaskRecord> tasks{
        execute(1000, 2000, 3000),            // on time
        execute(1000, 4000, 3000),            // finished late: a miss
        execute(1000, std::nullopt, 30000),   // unfinished, deadline before the run's end: a miss
        execute(1000, std::nullopt, 40000),   // unfinished, deadline after the run: not yet
        execute(1000, 5000, std::nullopt),    // no deadline
    };
    const auto m = run_metrics(tasks, one_day());
    EXPECT_EQ(m["deadline_tasks"].get<long>(), 4);
    EXPECT_EQ(m["deadline_misses"].get<long>(), 2);
    // The other metrics do not change with deadlines.
    EXPECT_EQ(m["execute_submitted"].get<long>(), 5);
    EXPECT_EQ(m["execute_completed"].get<long>(), 3);
}

TEST(RunMetricsDeadlines, AnExplicitEndDecidesForUnfinishedTasks) {
    auto run = one_day();
    run.end_s = 50000;
    const std::vector<TaskRecord> tasks{execute(1000, std::nullopt, 40000)};
    EXPECT_EQ(run_metrics(tasks, run)["deadline_misses"].get<long>(), 1);
    run.end_s = 39000;
    EXPECT_EQ(run_metrics(tasks, run)["deadline_misses"].get<long>(), 0);
}

TEST(RunMetricsDeadlines, NoDeadlinesNoMisses) {
    const std::vector<TaskRecord> tasks{execute(1000, 2000, std::nullopt),
                                        execute(1000, std::nullopt, std::nullopt)};
    const auto m = run_metrics(tasks, one_day());
    EXPECT_EQ(m["deadline_tasks"].get<long>(), 0);
    EXPECT_EQ(m["deadline_misses"].get<long>(), 0);
}

}  // namespace
}  // namespace roomwise::eval
