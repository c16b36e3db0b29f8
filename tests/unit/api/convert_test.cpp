// Task -> v1.Task on the wire: the deadline, and the dispatcher's latest plan while pending
// (gRPC fields and their proto3 JSON names, which REST and the dashboard read).
#include "api/convert.hpp"

#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <vector>

namespace roomwise::api {
namespace {

using namespace std::chrono_literals;

const domain::Timestamp kNow = domain::Timestamp{} + 1'800'000'000s;

domain::Task pending(domain::TaskId id) {
    domain::Task t;
    t.id = id;
    t.status = domain::TaskStatus::kPending;
    t.created_at = kNow - 1min;
    return t;
}

nlohmann::json json_of(const v1::Task& t) {
    std::string out;
    EXPECT_TRUE(google::protobuf::util::MessageToJsonString(t, &out).ok());
    return nlohmann::json::parse(out);
}

TEST(ConvertTaskTest, APendingTaskShowsItsLatestPlanAndDeadline) {
    services::PlanBoard board;
    auto task = pending(7);
    task.deadline = kNow + 1h;
    const std::vector<allocator::TaskPlan> plans{{7, kNow + 10min, kNow + 11min, 0.8, true}};
    board.post(kNow, plans, std::vector{task});
    v1::Task out;
    to_proto(task, &board, &out);
    EXPECT_EQ(out.deadline().seconds(), 1'800'003'600);
    ASSERT_TRUE(out.has_plan());
    EXPECT_DOUBLE_EQ(out.plan().p_success(), 0.8);
    EXPECT_EQ(out.plan().planned_start().seconds(), 1'800'000'600);
    EXPECT_EQ(out.plan().eta().seconds(), 1'800'000'660);
    EXPECT_TRUE(out.plan().deferred());
    EXPECT_EQ(out.plan().planned_at().seconds(), 1'800'000'000);

    const auto j = json_of(out);
    EXPECT_EQ(j["deadline"], "2027-01-15T09:00:00Z");
    EXPECT_DOUBLE_EQ(j["plan"]["pSuccess"].get<double>(), 0.8);
    EXPECT_EQ(j["plan"]["plannedStart"], "2027-01-15T08:10:00Z");
    EXPECT_EQ(j["plan"]["eta"], "2027-01-15T08:11:00Z");
    EXPECT_EQ(j["plan"]["deferred"], true);
}

TEST(ConvertTaskTest, NoPlanWhenNotPendingUnplannedOrWithoutABoard) {
    services::PlanBoard board;
    const std::vector<allocator::TaskPlan> plans{{7, kNow, kNow + 1min, 0.9, false}};
    board.post(kNow, plans, std::vector{pending(7), pending(8)});
    auto running = pending(7);
    running.status = domain::TaskStatus::kRunning;
    v1::Task out;
    to_proto(running, &board, &out);
    EXPECT_FALSE(out.has_plan());
    out.Clear();
    to_proto(pending(8), &board, &out);
    EXPECT_FALSE(out.has_plan());
    out.Clear();
    to_proto(pending(7), nullptr, &out);
    EXPECT_FALSE(out.has_plan());
    EXPECT_FALSE(out.has_deadline());
    EXPECT_FALSE(json_of(out).contains("plan"));
    EXPECT_FALSE(json_of(out).contains("deadline"));
}

}  // namespace
}  // namespace roomwise::api
