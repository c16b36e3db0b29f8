#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <limits>
#include <set>

#include "roomwise/v1/tasks.grpc.pb.h"
#include "server_env.hpp"

namespace roomwise::api::testing {
namespace {

using ::testing::HasSubstr;

// Points of the default office (simulator/worlds/office): rooms are 0.2..8.4 m (south row)
// and 11.6..19.8 m (north row) in y; the corridor runs between them.
constexpr double kRoom1X = 3.0, kRoom1Y = 4.0;          // inside room 1
constexpr double kCorridorX = 10.0, kCorridorY = 10.0;  // corridor: no room
constexpr double kWallX = 6.25, kWallY = 4.0;           // the wall between rooms 1 and 2

class TaskServiceTest : public ::testing::Test {
protected:
    void SetUp() override { stub_ = v1::TaskService::NewStub(ServerEnvironment::get().channel()); }

    grpc::Status submit(double x, double y, int priority, v1::Task* out,
                        std::int64_t dependency = 0) {
        v1::SubmitTaskRequest req;
        req.mutable_target()->set_x(x);
        req.mutable_target()->set_y(y);
        req.set_priority(priority);
        req.set_dependency(dependency);
        req.set_description("api test");
        return stub_->SubmitTask(context().get(), req, out);
    }

    v1::Task submit_ok(double x = kRoom1X, double y = kRoom1Y, int priority = 3) {
        v1::Task t;
        auto st = submit(x, y, priority, &t);
        EXPECT_TRUE(st.ok()) << st.error_message();
        return t;
    }

    std::unique_ptr<v1::TaskService::Stub> stub_;
};

TEST_F(TaskServiceTest, SubmitTaskReturnsAPendingTaskWithItsRoom) {
    const auto in_room = submit_ok(kRoom1X, kRoom1Y, 3);
    EXPECT_GT(in_room.id(), 0);
    EXPECT_EQ(in_room.status(), v1::TASK_STATUS_PENDING);
    EXPECT_EQ(in_room.type(), v1::TASK_TYPE_EXECUTE);
    EXPECT_EQ(in_room.priority(), 3);
    EXPECT_EQ(in_room.room_id(), 1);
    EXPECT_DOUBLE_EQ(in_room.target().x(), kRoom1X);
    EXPECT_DOUBLE_EQ(in_room.target().y(), kRoom1Y);
    EXPECT_EQ(in_room.description(), "api test");
    EXPECT_TRUE(in_room.has_created_at());

    const auto corridor = submit_ok(kCorridorX, kCorridorY, 2);
    EXPECT_GT(corridor.id(), in_room.id());
    EXPECT_EQ(corridor.room_id(), 0);
    EXPECT_EQ(corridor.status(), v1::TASK_STATUS_PENDING);
}

TEST_F(TaskServiceTest, PriorityOutsideTwoToFourIsInvalidAndNamed) {
    for (int priority : {1, 5}) {
        v1::Task t;
        auto st = submit(kRoom1X, kRoom1Y, priority, &t);
        EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << priority;
        EXPECT_THAT(st.error_message(), HasSubstr("priority"));
        EXPECT_THAT(st.error_message(), HasSubstr("got " + std::to_string(priority)));
    }
}

TEST_F(TaskServiceTest, NonFiniteCoordinatesAreInvalid) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (auto [x, y] : {std::pair{nan, kRoom1Y}, std::pair{kRoom1X, inf}, std::pair{-inf, 1.0}}) {
        v1::Task t;
        auto st = submit(x, y, 3, &t);
        EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << x << "," << y;
        EXPECT_THAT(st.error_message(), HasSubstr("finite"));
    }
}

TEST_F(TaskServiceTest, PointOutsideTheMapIsInvalidWithTheReason) {
    v1::Task t;
    auto st = submit(-5.0, 4.0, 3, &t);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("outside the map"));
}

TEST_F(TaskServiceTest, PointInAWallIsInvalidWithTheReason) {
    v1::Task t;
    auto st = submit(kWallX, kWallY, 3, &t);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("occupied"));
}

TEST_F(TaskServiceTest, MissingTargetIsInvalid) {
    v1::SubmitTaskRequest req;
    req.set_priority(3);
    v1::Task t;
    auto st = stub_->SubmitTask(context().get(), req, &t);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("target"));
}

TEST_F(TaskServiceTest, DependencyOnAMissingTaskIsNotFound) {
    v1::Task t;
    auto st = submit(kRoom1X, kRoom1Y, 3, &t, 987654321);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::NOT_FOUND) << st.error_message();
    EXPECT_THAT(st.error_message(), HasSubstr("987654321"));
}

TEST_F(TaskServiceTest, NegativeDependencyAndOverlongDescriptionAreInvalid) {
    v1::Task t;
    auto st = submit(kRoom1X, kRoom1Y, 3, &t, -4);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("-4"));

    v1::SubmitTaskRequest req;
    req.mutable_target()->set_x(kRoom1X);
    req.mutable_target()->set_y(kRoom1Y);
    req.set_priority(3);
    req.set_description(std::string(100000, 'd'));
    st = stub_->SubmitTask(context().get(), req, &t);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("description"));
}

TEST_F(TaskServiceTest, DependencyOnAnExistingTaskIsStored) {
    const auto first = submit_ok();
    v1::Task second;
    auto st = submit(kCorridorX, kCorridorY, 3, &second, first.id());
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(second.dependency(), first.id());
}

TEST_F(TaskServiceTest, SubmitChainMakesEachTaskDependOnThePreviousOne) {
    v1::SubmitChainRequest req;
    for (auto [x, y] : {std::pair{3.0, 4.0}, std::pair{9.0, 4.0}, std::pair{15.0, 15.0}}) {
        auto* p = req.add_points();
        p->set_x(x);
        p->set_y(y);
    }
    req.set_priority(4);
    req.set_description("chain");
    v1::SubmitChainResponse resp;
    auto st = stub_->SubmitChain(context().get(), req, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    ASSERT_EQ(resp.tasks_size(), 3);
    EXPECT_EQ(resp.tasks(0).dependency(), 0);
    EXPECT_EQ(resp.tasks(1).dependency(), resp.tasks(0).id());
    EXPECT_EQ(resp.tasks(2).dependency(), resp.tasks(1).id());
    EXPECT_EQ(resp.tasks(0).room_id(), 1);
    EXPECT_EQ(resp.tasks(1).room_id(), 2);
    EXPECT_EQ(resp.tasks(2).room_id(), 11);
    for (const auto& t : resp.tasks()) {
        EXPECT_EQ(t.priority(), 4);
        EXPECT_EQ(t.status(), v1::TASK_STATUS_PENDING);
    }
}

TEST_F(TaskServiceTest, SubmitChainRejectsAnEmptyChainAndABadPoint) {
    v1::SubmitChainRequest req;
    req.set_priority(3);
    v1::SubmitChainResponse resp;
    auto st = stub_->SubmitChain(context().get(), req, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);

    req.add_points()->set_x(3.0);
    req.mutable_points(0)->set_y(4.0);
    req.add_points()->set_x(kWallX);
    req.mutable_points(1)->set_y(kWallY);
    st = stub_->SubmitChain(context().get(), req, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("points[1]"));
}

TEST_F(TaskServiceTest, GetTaskReturnsTheTaskAndNotFoundForAnUnknownId) {
    const auto t = submit_ok();
    v1::GetTaskRequest req;
    req.set_id(t.id());
    v1::Task got;
    auto st = stub_->GetTask(context().get(), req, &got);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(got.id(), t.id());
    EXPECT_EQ(got.room_id(), t.room_id());
    EXPECT_EQ(got.status(), v1::TASK_STATUS_PENDING);

    req.set_id(876543210);
    st = stub_->GetTask(context().get(), req, &got);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_THAT(st.error_message(), HasSubstr("876543210"));
}

TEST_F(TaskServiceTest, ListTasksPagesThroughEveryTaskOnce) {
    std::set<std::int64_t> submitted;
    for (int i = 0; i < 5; ++i) submitted.insert(submit_ok().id());

    std::set<std::int64_t> seen;
    std::string token;
    int pages = 0;
    do {
        v1::ListTasksRequest req;
        req.set_page_size(2);
        req.set_page_token(token);
        v1::ListTasksResponse resp;
        auto st = stub_->ListTasks(context().get(), req, &resp);
        ASSERT_TRUE(st.ok()) << st.error_message();
        EXPECT_LE(resp.tasks_size(), 2);
        for (const auto& t : resp.tasks()) {
            EXPECT_TRUE(seen.insert(t.id()).second) << "task " << t.id() << " seen twice";
        }
        token = resp.next_page_token();
        ASSERT_LT(++pages, 10000);
    } while (!token.empty());
    for (auto id : submitted) EXPECT_TRUE(seen.contains(id)) << "task " << id << " never seen";
}

TEST_F(TaskServiceTest, ListTasksRejectsANegativePageSizeAndABadToken) {
    v1::ListTasksRequest req;
    req.set_page_size(-1);
    v1::ListTasksResponse resp;
    auto st = stub_->ListTasks(context().get(), req, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("-1"));

    req.set_page_size(2);
    req.set_page_token("not a token");
    st = stub_->ListTasks(context().get(), req, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST_F(TaskServiceTest, ListTasksFiltersByStatusAndType) {
    const auto pending = submit_ok();
    const auto canceled = submit_ok();
    {
        v1::CancelTaskRequest req;
        req.set_id(canceled.id());
        v1::Task out;
        ASSERT_TRUE(stub_->CancelTask(context().get(), req, &out).ok());
    }
    auto list_all = [&](v1::TaskStatus status, v1::TaskType type) {
        std::vector<v1::Task> all;
        std::string token;
        do {
            v1::ListTasksRequest req;
            req.set_page_size(100);
            req.set_page_token(token);
            req.set_status(status);
            req.set_type(type);
            v1::ListTasksResponse resp;
            auto st = stub_->ListTasks(context().get(), req, &resp);
            EXPECT_TRUE(st.ok()) << st.error_message();
            if (!st.ok()) break;
            all.insert(all.end(), resp.tasks().begin(), resp.tasks().end());
            token = resp.next_page_token();
        } while (!token.empty());
        return all;
    };
    auto contains = [](const std::vector<v1::Task>& ts, std::int64_t id) {
        return std::any_of(ts.begin(), ts.end(), [id](const v1::Task& t) { return t.id() == id; });
    };

    const auto pendings = list_all(v1::TASK_STATUS_PENDING, v1::TASK_TYPE_UNSPECIFIED);
    for (const auto& t : pendings) EXPECT_EQ(t.status(), v1::TASK_STATUS_PENDING);
    EXPECT_TRUE(contains(pendings, pending.id()));
    EXPECT_FALSE(contains(pendings, canceled.id()));

    const auto canceleds = list_all(v1::TASK_STATUS_CANCELED, v1::TASK_TYPE_EXECUTE);
    for (const auto& t : canceleds) {
        EXPECT_EQ(t.status(), v1::TASK_STATUS_CANCELED);
        EXPECT_EQ(t.type(), v1::TASK_TYPE_EXECUTE);
    }
    EXPECT_TRUE(contains(canceleds, canceled.id()));

    EXPECT_TRUE(
        list_all(v1::TASK_STATUS_UNSPECIFIED, v1::TASK_TYPE_GATHER_ENVIRONMENT_INFO).size() <
        list_all(v1::TASK_STATUS_UNSPECIFIED, v1::TASK_TYPE_UNSPECIFIED).size());
    for (const auto& t : list_all(v1::TASK_STATUS_UNSPECIFIED, v1::TASK_TYPE_CHARGING)) {
        EXPECT_EQ(t.type(), v1::TASK_TYPE_CHARGING);
    }
}

// Regression: a protobuf Timestamp beyond 2262 overflowed the 64-bit nanosecond clock and
// wrapped into the past (1829), so "created after 2999" listed everything and an earliest
// start in 2999 made a task eligible at once.
TEST_F(TaskServiceTest, FarTimestampsSaturateInsteadOfWrappingIntoThePast) {
    constexpr std::int64_t kYear2999 = 32472144000;  // 2999-01-01T00:00:00Z
    constexpr std::int64_t kYear2262 = 9183110400;   // 2261-01-01T00:00:00Z
    const auto existing = submit_ok();

    v1::ListTasksRequest after;
    after.mutable_created_after()->set_seconds(kYear2999);
    v1::ListTasksResponse resp;
    auto st = stub_->ListTasks(context().get(), after, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(resp.tasks_size(), 0);

    v1::ListTasksRequest before;
    before.mutable_created_before()->set_seconds(kYear2999);
    before.set_page_size(1000);
    before.set_status(v1::TASK_STATUS_PENDING);
    st = stub_->ListTasks(context().get(), before, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_GT(resp.tasks_size(), 0);

    v1::SubmitTaskRequest req;
    req.mutable_target()->set_x(kRoom1X);
    req.mutable_target()->set_y(kRoom1Y);
    req.set_priority(3);
    req.mutable_earliest_start()->set_seconds(kYear2999);
    v1::Task t;
    st = stub_->SubmitTask(context().get(), req, &t);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_GT(t.earliest_start().seconds(), kYear2262);
    EXPECT_GT(existing.id(), 0);
}

TEST_F(TaskServiceTest, ADeadlineIsStoredAndReturnedOnTheTaskAndItsChain) {
    const auto in_an_hour = std::time(nullptr) + 3600;
    v1::SubmitTaskRequest req;
    req.mutable_target()->set_x(kRoom1X);
    req.mutable_target()->set_y(kRoom1Y);
    req.set_priority(3);
    req.mutable_deadline()->set_seconds(in_an_hour);
    v1::Task t;
    auto st = stub_->SubmitTask(context().get(), req, &t);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(t.deadline().seconds(), in_an_hour);
    v1::GetTaskRequest get;
    get.set_id(t.id());
    v1::Task got;
    ASSERT_TRUE(stub_->GetTask(context().get(), get, &got).ok());
    EXPECT_EQ(got.deadline().seconds(), in_an_hour);
    EXPECT_FALSE(got.has_plan());  // the thesis policy (the default) plans nothing
    EXPECT_FALSE(submit_ok().has_deadline());

    v1::SubmitChainRequest chain;
    for (double x : {2.0, 4.0}) {
        auto* p = chain.add_points();
        p->set_x(x);
        p->set_y(kRoom1Y);
    }
    chain.set_priority(2);
    chain.mutable_deadline()->set_seconds(in_an_hour + 60);
    v1::SubmitChainResponse resp;
    st = stub_->SubmitChain(context().get(), chain, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    ASSERT_EQ(resp.tasks_size(), 2);
    for (const auto& c : resp.tasks()) EXPECT_EQ(c.deadline().seconds(), in_an_hour + 60);

    v1::ListTasksRequest list;
    list.set_page_size(1000);
    v1::ListTasksResponse page;
    ASSERT_TRUE(stub_->ListTasks(context().get(), list, &page).ok());
    bool seen = false;
    for (const auto& l : page.tasks()) {
        if (l.id() == t.id()) seen = l.deadline().seconds() == in_an_hour;
    }
    EXPECT_TRUE(seen);
}

TEST_F(TaskServiceTest, ADeadlineInThePastOrOutOfRangeIsInvalidAndNamed) {
    v1::SubmitTaskRequest req;
    req.mutable_target()->set_x(kRoom1X);
    req.mutable_target()->set_y(kRoom1Y);
    req.set_priority(3);
    req.mutable_deadline()->set_seconds(std::time(nullptr) - 60);
    v1::Task t;
    auto st = stub_->SubmitTask(context().get(), req, &t);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("deadline"));
    EXPECT_THAT(st.error_message(), HasSubstr("in the past"));

    req.mutable_deadline()->set_seconds(std::time(nullptr) + 60);
    req.mutable_deadline()->set_nanos(-1);
    st = stub_->SubmitTask(context().get(), req, &t);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("deadline"));

    v1::SubmitChainRequest chain;
    auto* p = chain.add_points();
    p->set_x(kRoom1X);
    p->set_y(kRoom1Y);
    chain.set_priority(3);
    chain.mutable_deadline()->set_seconds(std::time(nullptr) - 60);
    v1::SubmitChainResponse resp;
    st = stub_->SubmitChain(context().get(), chain, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("deadline"));
}

TEST_F(TaskServiceTest, CancelPendingThenAgainThenUnknown) {
    const auto t = submit_ok();
    v1::CancelTaskRequest req;
    req.set_id(t.id());
    req.set_reason("no longer needed");
    v1::Task out;
    auto st = stub_->CancelTask(context().get(), req, &out);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(out.id(), t.id());
    EXPECT_EQ(out.status(), v1::TASK_STATUS_CANCELED);

    st = stub_->CancelTask(context().get(), req, &out);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
    EXPECT_THAT(st.error_message(), HasSubstr(std::to_string(t.id())));

    req.set_id(765432109);
    st = stub_->CancelTask(context().get(), req, &out);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::NOT_FOUND);
}

}  // namespace
}  // namespace roomwise::api::testing
