#include "app/dashboard_snapshot.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include <nlohmann/json.hpp>

#include "api/convert.hpp"

namespace roomwise::app {
namespace {

domain::Timestamp monday_10am() {
    using namespace std::chrono;
    return sys_days{year{2026} / June / 1} + 10h;
}

// The dashboard (web/src/main.ts) reads these names and numbers: the snapshot prints the JSON
// the hand-spliced one it replaces did (counts as numbers, every list present; keys may come in
// another order, which JSON.parse does not see).
TEST(DashboardSnapshot, PrintsTheJsonTheDashboardReads) {
    v1::DashboardSnapshot s;
    api::to_proto(monday_10am(), s.mutable_clock());
    s.set_speed(120.0);
    (*s.mutable_task_counts())["TASK_STATUS_PENDING"] = 3;
    auto* c = s.add_task_counts_by_type();
    c->set_status(v1::TASK_STATUS_PENDING);
    c->set_type(v1::TASK_TYPE_EXECUTE);
    c->set_count(3);
    s.mutable_recent_tasks();
    s.mutable_running_tasks();
    s.set_streams(2);
    const auto json = to_json(s);
    EXPECT_EQ(nlohmann::json::parse(json), nlohmann::json::parse(
              R"({"clock":"2026-06-01T10:00:00Z","speed":120,"robots":[],"doors":[],)"
              R"("stations":[],"taskCounts":{"TASK_STATUS_PENDING":3},)"
              R"("taskCountsByType":[{"status":"TASK_STATUS_PENDING","type":"TASK_TYPE_EXECUTE",)"
              R"("count":3}],"recentTasks":{"tasks":[],"nextPageToken":""},)"
              R"("runningTasks":{"tasks":[],"nextPageToken":""},"streams":2})"))
        << json;
    EXPECT_EQ(json.find('\n'), std::string::npos);  // one SSE data line
}

TEST(DashboardSnapshot, ARobotWithItsCurrentTaskAndATask) {
    v1::DashboardSnapshot s;
    auto* r = s.add_robots();
    r->set_id("robot-1");
    r->set_battery(87.5);
    r->mutable_pose()->set_x(3.5);
    r->set_connected(true);
    r->set_current_task_id(42);
    auto* t = s.mutable_running_tasks()->add_tasks();
    t->set_id(42);
    t->set_status(v1::TASK_STATUS_RUNNING);
    const auto json = to_json(s);
    EXPECT_NE(json.find(R"("robots":[{"id":"robot-1","battery":87.5,"pose":{"x":3.5,"y":0,"yaw":0},)"
                        R"("connected":true,)"),
              std::string::npos)
        << json;
    EXPECT_NE(json.find(R"("currentTaskId":"42")"), std::string::npos) << json;  // int64: string
    EXPECT_NE(json.find(R"("runningTasks":{"tasks":[{"id":"42",)"), std::string::npos) << json;
    EXPECT_NE(json.find(R"("status":"TASK_STATUS_RUNNING")"), std::string::npos) << json;
    EXPECT_EQ(json.find('\n'), std::string::npos);  // one SSE data line
}

}  // namespace
}  // namespace roomwise::app
