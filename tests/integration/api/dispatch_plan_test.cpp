// The expected policy's plans on the wire (issue 18): a pending task's latest plan on GetTask,
// ListTasks and the REST gateway, none once it is handed out. Its own server (this executable's
// ServerEnvironment runs --dispatch-policy expected); label pg.
#include <gtest/gtest.h>

#include <httplib.h>

#include <nlohmann/json.hpp>

#include "fake_robot.hpp"
#include "roomwise/v1/tasks.grpc.pb.h"
#include "server_env.hpp"

namespace roomwise::api::testing {
namespace {

const bool kExpectedPolicy = [] {
    set_config_hook([](app::Config& c) { c.dispatch_policy = allocator::DispatchPolicy::kExpected; });
    return true;
}();

class DispatchPlanTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(kExpectedPolicy);
        tasks_ = v1::TaskService::NewStub(ServerEnvironment::get().channel());
        link_ = v1::RobotLink::NewStub(ServerEnvironment::get().channel());
    }
    std::int64_t submit(double x, double y) {
        v1::SubmitTaskRequest req;
        req.mutable_target()->set_x(x);
        req.mutable_target()->set_y(y);
        req.set_priority(3);
        v1::Task t;
        auto st = tasks_->SubmitTask(context().get(), req, &t);
        EXPECT_TRUE(st.ok()) << st.error_message();
        EXPECT_FALSE(t.has_plan());  // no decision has seen it yet
        return t.id();
    }
    v1::Task get(std::int64_t id) { return get_task(*tasks_, id); }

    std::unique_ptr<v1::TaskService::Stub> tasks_;
    std::unique_ptr<v1::RobotLink::Stub> link_;
};

TEST_F(DispatchPlanTest, APendingTaskShowsTheLatestPlanAndAHandedOutOneNone) {
    // Two tasks in rooms 1 and 2 of the office; one robot asks once and gets one of them.
    const auto a = submit(3.0, 4.0);
    const auto b = submit(9.0, 4.0);
    FakeRobot robot(*link_, "plan-test-robot");
    robot.send(hello(robot.id(), 80.0));
    auto welcome = robot.next();
    ASSERT_TRUE(welcome && welcome->has_welcome()) << (welcome ? welcome->DebugString() : "closed");
    robot.send(task_request(robot.id(), 80.0));
    auto msg = robot.next();
    ASSERT_TRUE(msg) << "closed";

    const auto ta = get(a), tb = get(b);
    int pending = 0;
    for (const auto& t : {ta, tb}) {
        if (t.status() == v1::TASK_STATUS_RUNNING) {
            EXPECT_FALSE(t.has_plan()) << t.DebugString();
            continue;
        }
        ASSERT_EQ(t.status(), v1::TASK_STATUS_PENDING);
        ++pending;
        ASSERT_TRUE(t.has_plan()) << t.DebugString();
        EXPECT_GT(t.plan().p_success(), 0.0);
        EXPECT_LE(t.plan().p_success(), 1.0);
        EXPECT_TRUE(t.plan().has_planned_start());
        EXPECT_GE(t.plan().eta().seconds(), t.plan().planned_start().seconds());
        EXPECT_GE(t.plan().planned_start().seconds(), t.plan().planned_at().seconds());

        // The same over REST and in ListTasks.
        httplib::Client http("127.0.0.1", ServerEnvironment::get().http_port());
        auto r = http.Get("/v1/tasks/" + std::to_string(t.id()));
        ASSERT_TRUE(r && r->status == 200) << (r ? r->body : "no reply");
        const auto j = nlohmann::json::parse(r->body);
        ASSERT_TRUE(j.contains("plan")) << r->body;
        EXPECT_DOUBLE_EQ(j["plan"]["pSuccess"].get<double>(), t.plan().p_success());
        EXPECT_TRUE(j["plan"].contains("plannedStart") && j["plan"].contains("eta")) << r->body;

        v1::ListTasksRequest list;
        list.set_status(v1::TASK_STATUS_PENDING);
        v1::ListTasksResponse page;
        ASSERT_TRUE(tasks_->ListTasks(context().get(), list, &page).ok());
        bool listed = false;
        for (const auto& l : page.tasks()) {
            if (l.id() == t.id()) listed = l.has_plan() && l.plan().p_success() == t.plan().p_success();
        }
        EXPECT_TRUE(listed);
    }
    // Either one was handed out and the other planned, or (every chain deferred) both planned.
    EXPECT_GE(pending, 1);
    if (msg->has_goal()) {
        EXPECT_EQ(pending, 1);
    }
    robot.finish();
}

}  // namespace
}  // namespace roomwise::api::testing
