#include <gtest/gtest.h>

#include "roomwise/v1/tasks.grpc.pb.h"
#include "server_env.hpp"

namespace roomwise::api::testing {
namespace {

// Listed last in CMakeLists.txt, so it runs after the other suites (each of which opens its own
// channel, so it would also be safe earlier).
TEST(RestartTest, ATaskSurvivesARestartOnTheSameDataDirectory) {
    std::int64_t id = 0;
    {
        auto stub = v1::TaskService::NewStub(ServerEnvironment::get().channel());
        v1::SubmitTaskRequest req;
        req.mutable_target()->set_x(3.0);
        req.mutable_target()->set_y(15.0);
        req.set_priority(2);
        req.set_description("survives restart");
        v1::Task t;
        auto st = stub->SubmitTask(context().get(), req, &t);
        ASSERT_TRUE(st.ok()) << st.error_message();
        id = t.id();
    }
    ServerEnvironment::get().restart();
    auto stub = v1::TaskService::NewStub(ServerEnvironment::get().channel());
    v1::GetTaskRequest req;
    req.set_id(id);
    v1::Task t;
    auto st = stub->GetTask(context().get(), req, &t);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(t.description(), "survives restart");
    EXPECT_EQ(t.room_id(), 9);
    EXPECT_EQ(t.status(), v1::TASK_STATUS_PENDING);
}

}  // namespace
}  // namespace roomwise::api::testing
