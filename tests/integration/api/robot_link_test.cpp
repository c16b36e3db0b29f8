#include <gmock/gmock.h>
#include <google/protobuf/util/time_util.h>
#include <gtest/gtest.h>

#include <httplib.h>

#include <algorithm>
#include <barrier>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "roomwise/v1/environment.grpc.pb.h"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "roomwise/v1/tasks.grpc.pb.h"
#include "roomwise/v1/weights.grpc.pb.h"
#include "fake_robot.hpp"
#include "server_env.hpp"

namespace roomwise::api::testing {
namespace {

v1::RobotMessage result(const v1::TaskGoal& goal, std::int64_t token, bool succeeded) {
    v1::RobotMessage m;
    auto* r = m.mutable_result();
    for (auto id : goal.task_ids()) r->add_task_ids(id);
    r->set_type(goal.type());
    r->set_succeeded(succeeded);
    r->set_description(succeeded ? "" : "stuck");
    r->set_attempt_token(token);
    r->set_goals_reached(succeeded ? goal.goals_size() : 0);
    r->set_battery(45.0);
    return m;
}

/// A sample of the server's /metrics, e.g. `roomwise_task_request_stage_seconds_count{stage="claim"}`;
/// -1 when it is missing.
double scrape(const std::string& series) {
    httplib::Client http("127.0.0.1", ServerEnvironment::get().http_port());
    auto r = http.Get("/metrics");
    if (!r || r->status != 200) return -1.0;
    std::istringstream in(r->body);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(series + " ", 0) == 0) return std::atof(line.c_str() + series.size() + 1);
    }
    return -1.0;
}

class RobotLinkTest : public ::testing::Test {
protected:
    void SetUp() override {
        auto channel = ServerEnvironment::get().channel();
        link_ = v1::RobotLink::NewStub(channel);
        tasks_ = v1::TaskService::NewStub(channel);
        env_ = v1::EnvironmentService::NewStub(channel);
        weights_ = v1::WeightsService::NewStub(channel);
        // Only the task under test is to be handed out: no gather tasks, no other pending work.
        ASSERT_TRUE(weights_->GetWeights(context().get(), {}, &original_weights_).ok());
        v1::UpdateWeightsRequest w;
        *w.mutable_weights() = original_weights_;
        w.mutable_weights()->mutable_thresholds()->set_gather_enabled(false);
        v1::Weights out;
        auto st = weights_->UpdateWeights(context().get(), w, &out);
        ASSERT_TRUE(st.ok()) << st.error_message();
        cancel_all_pending();
    }

    void TearDown() override {
        v1::UpdateWeightsRequest w;
        *w.mutable_weights() = original_weights_;
        v1::Weights out;
        EXPECT_TRUE(weights_->UpdateWeights(context().get(), w, &out).ok());
    }

    void cancel_all_pending() {
        std::vector<std::int64_t> ids;
        std::string token;
        do {
            v1::ListTasksRequest req;
            req.set_status(v1::TASK_STATUS_PENDING);
            req.set_page_size(1000);
            req.set_page_token(token);
            v1::ListTasksResponse resp;
            auto st = tasks_->ListTasks(context().get(), req, &resp);
            ASSERT_TRUE(st.ok()) << st.error_message();
            for (const auto& t : resp.tasks()) ids.push_back(t.id());
            token = resp.next_page_token();
        } while (!token.empty());
        for (auto id : ids) {
            v1::CancelTaskRequest req;
            req.set_id(id);
            v1::Task out;
            (void)tasks_->CancelTask(context().get(), req, &out);
        }
    }

    v1::Task submit(double x, double y) {
        v1::SubmitTaskRequest req;
        req.mutable_target()->set_x(x);
        req.mutable_target()->set_y(y);
        req.set_priority(4);
        v1::Task t;
        auto st = tasks_->SubmitTask(context().get(), req, &t);
        EXPECT_TRUE(st.ok()) << st.error_message();
        return t;
    }

    /// A chain of three points through rooms 10-12 (one assignment for one robot); its ids.
    std::vector<std::int64_t> submit_chain() {
        v1::SubmitChainRequest req;
        for (double x : {9.4, 15.6, 21.9}) {
            auto* p = req.add_points();
            p->set_x(x);
            p->set_y(12.0);
        }
        req.set_priority(4);
        v1::SubmitChainResponse resp;
        auto st = tasks_->SubmitChain(context().get(), req, &resp);
        EXPECT_TRUE(st.ok()) << st.error_message();
        std::vector<std::int64_t> ids;
        for (const auto& t : resp.tasks()) ids.push_back(t.id());
        return ids;
    }

    v1::Task get(std::int64_t id) { return get_task(*tasks_, id); }

    std::unique_ptr<v1::RobotLink::Stub> link_;
    std::unique_ptr<v1::TaskService::Stub> tasks_;
    std::unique_ptr<v1::EnvironmentService::Stub> env_;
    std::unique_ptr<v1::WeightsService::Stub> weights_;
    v1::Weights original_weights_;
};

TEST_F(RobotLinkTest, HelloTaskFeedbackResultAndCharging) {
    const auto task = submit(9.0, 4.0);  // inside room 2
    ASSERT_GT(task.id(), 0);

    FakeRobot robot(*link_, "api-test-robot-1");
    robot.send(hello(robot.id(), 60.0));
    auto welcome = robot.next();
    ASSERT_TRUE(welcome && welcome->has_welcome()) << (welcome ? welcome->DebugString() : "closed");
    EXPECT_EQ(welcome->welcome().robot_id(), robot.id());
    EXPECT_EQ(welcome->welcome().held_task_ids_size(), 0);
    EXPECT_GT(welcome->welcome().lease_seconds(), 0.0);
    EXPECT_DOUBLE_EQ(welcome->welcome().clock().speed(), 1.0);

    // A task request at battery 50 in the corridor: the one pending task.
    robot.send(task_request(robot.id(), 50.0));
    auto msg = robot.next();
    ASSERT_TRUE(msg && msg->has_goal()) << (msg ? msg->DebugString() : "closed");
    const auto goal = msg->goal();
    EXPECT_EQ(goal.type(), v1::TASK_TYPE_EXECUTE);
    ASSERT_EQ(goal.task_ids_size(), 1);
    EXPECT_EQ(goal.task_ids(0), task.id());
    ASSERT_GE(goal.goals_size(), 1);
    EXPECT_EQ(goal.goals(0).task_id(), task.id());
    EXPECT_NEAR(goal.goals(0).point().x(), 9.0, 1e-9);
    EXPECT_NEAR(goal.goals(0).point().y(), 4.0, 1e-9);
    EXPECT_EQ(goal.goals(0).door_id(), 2);
    EXPECT_GT(goal.path_size(), 0);
    EXPECT_NE(goal.attempt_token(), 0);
    EXPECT_FALSE(goal.explanation().empty());
    EXPECT_EQ(get(task.id()).status(), v1::TASK_STATUS_RUNNING);
    EXPECT_EQ(get(task.id()).robot_id(), robot.id());

    // Feedback with a door measurement: acknowledged by its id and stored.
    {
        v1::RobotMessage m;
        auto* fb = m.mutable_feedback();
        fb->set_task_id(task.id());
        fb->set_attempt_token(goal.attempt_token());
        fb->set_battery(49.0);
        auto* meas = fb->add_measurements();
        meas->set_robot_id(robot.id());
        meas->set_door_id(2);
        *meas->mutable_measured_at() = google::protobuf::util::TimeUtil::GetCurrentTime();
        meas->set_open(true);
        meas->set_measurement_id(4242);
        const auto seq = robot.send(m);
        auto ack = robot.next(seq);
        ASSERT_TRUE(ack && ack->has_ack());
        EXPECT_TRUE(ack->ack().ok()) << ack->ack().error();
        EXPECT_THAT(ack->ack().measurement_ids(), ::testing::ElementsAre(4242u));

        v1::ListMeasurementsRequest req;
        req.set_door_id(2);
        req.set_page_size(100);
        v1::ListMeasurementsResponse resp;
        auto st = env_->ListMeasurements(context().get(), req, &resp);
        ASSERT_TRUE(st.ok()) << st.error_message();
        EXPECT_TRUE(std::any_of(resp.measurements().begin(), resp.measurements().end(),
                                [&](const v1::Measurement& x) {
                                    return x.robot_id() == robot.id() && x.door_id() == 2 &&
                                           x.open();
                                }))
            << resp.DebugString();
    }

    // The robot is listed as connected.
    {
        v1::ListRobotsResponse resp;
        ASSERT_TRUE(env_->ListRobots(context().get(), {}, &resp).ok());
        auto it = std::find_if(resp.robots().begin(), resp.robots().end(),
                               [&](const v1::Robot& r) { return r.id() == robot.id(); });
        ASSERT_NE(it, resp.robots().end());
        EXPECT_TRUE(it->connected());
    }

    // A result with a stale attempt token changes nothing.
    {
        const auto seq = robot.send(result(goal, goal.attempt_token() + 1000, false));
        ASSERT_TRUE(robot.next(seq));
        const auto t = get(task.id());
        EXPECT_EQ(t.status(), v1::TASK_STATUS_RUNNING);
        EXPECT_EQ(t.robot_id(), robot.id());
    }

    // The right token completes it.
    {
        const auto seq = robot.send(result(goal, goal.attempt_token(), true));
        ASSERT_TRUE(robot.next(seq));
        const auto t = get(task.id());
        EXPECT_EQ(t.status(), v1::TASK_STATUS_RAN_TO_COMPLETION);
        EXPECT_TRUE(t.has_finish_time());
    }

    // Battery 5: a charging goal with a station.
    robot.send(task_request(robot.id(), 5.0));
    msg = robot.next();
    ASSERT_TRUE(msg && msg->has_goal()) << (msg ? msg->DebugString() : "closed");
    EXPECT_EQ(msg->goal().type(), v1::TASK_TYPE_CHARGING);
    EXPECT_GE(msg->goal().station_id(), 1);
    EXPECT_LE(msg->goal().station_id(), 3);
    EXPECT_GT(msg->goal().charge_to(), 5.0);
    EXPECT_NE(msg->goal().attempt_token(), 0);

    // Only execute tasks can be prerequisites.
    {
        v1::SubmitTaskRequest req;
        req.mutable_target()->set_x(3.0);
        req.mutable_target()->set_y(4.0);
        req.set_priority(3);
        req.set_dependency(msg->goal().task_ids(0));
        v1::Task out;
        auto st = tasks_->SubmitTask(context().get(), req, &out);
        EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << st.error_message();
        EXPECT_THAT(st.error_message(),
                    ::testing::HasSubstr(std::to_string(msg->goal().task_ids(0))));
    }

    // ListTasks by robot: the execute task and the charging task.
    {
        v1::ListTasksRequest req;
        req.set_robot_id(robot.id());
        v1::ListTasksResponse resp;
        ASSERT_TRUE(tasks_->ListTasks(context().get(), req, &resp).ok());
        ASSERT_EQ(resp.tasks_size(), 2) << resp.DebugString();
        for (const auto& t : resp.tasks()) EXPECT_EQ(t.robot_id(), robot.id());
    }

    // Finish the charge so the station is free again for later tests.
    {
        const auto seq = robot.send(result(msg->goal(), msg->goal().attempt_token(), true));
        ASSERT_TRUE(robot.next(seq));
    }
    EXPECT_TRUE(robot.finish().ok());
}

v1::RobotMessage feedback(int door_id, std::uint64_t measurement_id) {
    v1::RobotMessage m;
    auto* meas = m.mutable_feedback()->add_measurements();
    meas->set_door_id(door_id);
    *meas->mutable_measured_at() = google::protobuf::util::TimeUtil::GetCurrentTime();
    meas->set_open(false);
    meas->set_measurement_id(measurement_id);
    return m;
}

TEST_F(RobotLinkTest, AFutureDatedMeasurementIsRefusedNamingTheFieldAndNotStored) {
    FakeRobot robot(*link_, "api-test-robot-clock");
    robot.send(hello(robot.id(), 80.0));
    ASSERT_TRUE(robot.next());  // Welcome
    auto m = feedback(6, 7001);
    auto* meas = m.mutable_feedback()->mutable_measurements(0);
    meas->mutable_measured_at()->set_seconds(meas->measured_at().seconds() + 3600);
    const auto seq = robot.send(m);
    auto ack = robot.next(seq);
    ASSERT_TRUE(ack && ack->has_ack());
    EXPECT_TRUE(ack->ack().ok());
    EXPECT_THAT(ack->ack().error(), ::testing::HasSubstr("after the server's clock"));
    // Named as rejected, so the robot drops it instead of resending it for ever.
    EXPECT_THAT(ack->ack().measurement_ids(), ::testing::IsEmpty());
    ASSERT_EQ(ack->ack().rejected_measurements_size(), 1);
    EXPECT_EQ(ack->ack().rejected_measurements(0).measurement_id(), 7001u);
    EXPECT_EQ(ack->ack().rejected_measurements(0).reason(), "future");
    v1::ListMeasurementsRequest req;
    req.set_door_id(6);
    req.set_page_size(1000);
    v1::ListMeasurementsResponse resp;
    ASSERT_TRUE(env_->ListMeasurements(context().get(), req, &resp).ok());
    for (const auto& x : resp.measurements()) EXPECT_NE(x.robot_id(), robot.id());
    EXPECT_TRUE(robot.finish().ok());
}

TEST_F(RobotLinkTest, ResentMeasurementIsStoredOnceAndAnUnknownDoorIsDropped) {
    FakeRobot robot(*link_, "api-test-robot-3");
    robot.send(hello(robot.id(), 80.0));
    ASSERT_TRUE(robot.next());  // Welcome
    auto count = [&] {
        v1::ListMeasurementsRequest req;
        req.set_door_id(7);
        req.set_page_size(1000);
        v1::ListMeasurementsResponse resp;
        EXPECT_TRUE(env_->ListMeasurements(context().get(), req, &resp).ok());
        return std::count_if(resp.measurements().begin(), resp.measurements().end(),
                             [&](const v1::Measurement& x) { return x.robot_id() == robot.id(); });
    };
    for (int i = 0; i < 2; ++i) {
        const auto seq = robot.send(feedback(7, 99));
        auto ack = robot.next(seq);
        ASSERT_TRUE(ack);
        EXPECT_TRUE(ack->ack().ok()) << ack->ack().error();
        EXPECT_THAT(ack->ack().measurement_ids(), ::testing::ElementsAre(99u));
    }
    EXPECT_EQ(count(), 1);

    // Three more on door 8, walked one per page: each seen once, the last token empty.
    for (std::uint64_t id : {201u, 202u, 203u}) {
        const auto s = robot.send(feedback(8, id));
        ASSERT_TRUE(robot.next(s));
    }
    {
        std::set<std::int64_t> seen;
        std::string token;
        int pages = 0;
        do {
            v1::ListMeasurementsRequest req;
            req.set_door_id(8);
            req.set_page_size(1);
            req.set_page_token(token);
            v1::ListMeasurementsResponse resp;
            auto st = env_->ListMeasurements(context().get(), req, &resp);
            ASSERT_TRUE(st.ok()) << st.error_message();
            ASSERT_LE(resp.measurements_size(), 1);
            for (const auto& x : resp.measurements()) {
                EXPECT_EQ(x.door_id(), 8);
                EXPECT_TRUE(seen.insert(x.id()).second) << "measurement " << x.id() << " twice";
            }
            token = resp.next_page_token();
            ASSERT_LT(++pages, 100);
        } while (!token.empty());
        EXPECT_EQ(seen.size(), 3u);

        v1::ListMeasurementsRequest bad;
        bad.set_page_token("garbage");
        v1::ListMeasurementsResponse resp;
        EXPECT_EQ(env_->ListMeasurements(context().get(), bad, &resp).error_code(),
                  grpc::StatusCode::INVALID_ARGUMENT);
    }

    // A state update is acknowledged; an invalid task request gets NoTask, not a dropped stream.
    {
        v1::RobotMessage m;
        m.mutable_state()->set_battery(77.0);
        m.mutable_state()->mutable_pose()->set_x(12.0);
        m.mutable_state()->mutable_pose()->set_y(10.0);
        const auto s = robot.send(m);
        auto ack = robot.next(s);
        ASSERT_TRUE(ack);
        EXPECT_TRUE(ack->ack().ok());
        robot.send(task_request(robot.id(), 150.0));
        auto no = robot.next();
        ASSERT_TRUE(no && no->has_no_task()) << (no ? no->DebugString() : "closed");
        EXPECT_THAT(no->no_task().reason(), ::testing::HasSubstr("150"));
    }

    // A door the building does not have: rejected by name (issue 14: it was acked as stored and
    // silently dropped), so the robot forgets it instead of resending it forever.
    const auto seq = robot.send(feedback(999, 100));
    auto ack = robot.next(seq);
    ASSERT_TRUE(ack);
    EXPECT_TRUE(ack->ack().ok()) << ack->ack().error();
    EXPECT_THAT(ack->ack().measurement_ids(), ::testing::IsEmpty());
    ASSERT_EQ(ack->ack().rejected_measurements_size(), 1);
    EXPECT_EQ(ack->ack().rejected_measurements(0).measurement_id(), 100u);
    EXPECT_EQ(ack->ack().rejected_measurements(0).reason(), "unknown_door");
    EXPECT_THAT(ack->ack().rejected_measurements(0).message(), ::testing::HasSubstr("999"));
    v1::ListMeasurementsRequest req;
    req.set_door_id(999);
    v1::ListMeasurementsResponse resp;
    ASSERT_TRUE(env_->ListMeasurements(context().get(), req, &resp).ok());
    EXPECT_EQ(resp.measurements_size(), 0);
    EXPECT_TRUE(robot.finish().ok());
}

// Issue 14: one bad reading made the server refuse the whole feedback, and since the robot forgets
// only acked measurements, it blocked every later one. Each is now decided on its own.
TEST_F(RobotLinkTest, EachMeasurementIsDecidedOnItsOwn) {
    const double future_before = scrape(R"(roomwise_measurements_rejected_total{reason="future"})");
    const double unknown_before =
        scrape(R"(roomwise_measurements_rejected_total{reason="unknown_door"})");
    ASSERT_GE(future_before, 0.0);
    FakeRobot robot(*link_, "api-test-robot-mixed");
    robot.send(hello(robot.id(), 80.0));
    ASSERT_TRUE(robot.next());
    v1::RobotMessage m;
    m.mutable_feedback()->set_battery(80.0);
    const auto now = google::protobuf::util::TimeUtil::GetCurrentTime();
    auto add = [&](int door, std::uint64_t id, google::protobuf::Timestamp at) {
        auto* x = m.mutable_feedback()->add_measurements();
        x->set_door_id(door);
        *x->mutable_measured_at() = at;
        x->set_open(true);
        x->set_measurement_id(id);
    };
    add(5, 301, now);
    add(4242, 302, now);                                                         // unknown door
    add(6, 303, now + google::protobuf::util::TimeUtil::SecondsToDuration(86400));  // tomorrow
    google::protobuf::Timestamp broken;
    broken.set_seconds(now.seconds());
    broken.set_nanos(2000000000);  // no valid timestamp
    add(7, 304, broken);
    add(6, 305, now);
    const auto seq = robot.send(m);
    auto ack = robot.next(seq);
    ASSERT_TRUE(ack);
    EXPECT_TRUE(ack->ack().ok()) << ack->ack().error();
    EXPECT_THAT(ack->ack().measurement_ids(), ::testing::UnorderedElementsAre(301u, 305u));
    std::map<std::uint64_t, std::string> reasons;
    for (const auto& r : ack->ack().rejected_measurements()) reasons[r.measurement_id()] = r.reason();
    EXPECT_EQ(reasons, (std::map<std::uint64_t, std::string>{
                           {302, "unknown_door"}, {303, "future"}, {304, "bad_time"}}));
    EXPECT_THAT(ack->ack().error(), ::testing::HasSubstr("3 of 5"));

    v1::ListMeasurementsRequest req;
    req.set_robot_id(robot.id());
    req.set_page_size(100);
    v1::ListMeasurementsResponse resp;
    ASSERT_TRUE(env_->ListMeasurements(context().get(), req, &resp).ok());
    std::set<int> doors;
    for (const auto& x : resp.measurements()) doors.insert(x.door_id());
    EXPECT_EQ(doors, (std::set<int>{5, 6}));
    EXPECT_EQ(resp.measurements_size(), 2);
    EXPECT_EQ(scrape(R"(roomwise_measurements_rejected_total{reason="future"})"), future_before + 1);
    EXPECT_EQ(scrape(R"(roomwise_measurements_rejected_total{reason="unknown_door"})"),
              unknown_before + 1);
    EXPECT_TRUE(robot.finish().ok());
}

// Issue 14: a second stream with a live robot's id silently took over its tasks.
TEST_F(RobotLinkTest, ASecondLiveStreamForOneRobotIsRefused) {
    FakeRobot first(*link_, "api-test-robot-twice");
    first.send(hello(first.id(), 80.0));
    ASSERT_TRUE(first.next());
    FakeRobot second(*link_, "api-test-robot-twice");
    second.send(hello(second.id(), 80.0));
    const auto st = second.finish();
    EXPECT_EQ(st.error_code(), grpc::StatusCode::ALREADY_EXISTS) << st.error_message();
    EXPECT_THAT(st.error_message(), ::testing::HasSubstr("api-test-robot-twice"));
    // The first is untouched.
    v1::RobotMessage state;
    state.mutable_state()->set_battery(70.0);
    const auto seq = first.send(state);
    auto ack = first.next(seq);
    ASSERT_TRUE(ack);
    EXPECT_TRUE(ack->ack().ok());
    // A stream may not change its robot id with a second Hello.
    first.send(hello("api-test-robot-other", 80.0));
    EXPECT_EQ(first.finish().error_code(), grpc::StatusCode::FAILED_PRECONDITION);
}

// Issue 14: the chain's one result completed only its first task (each row had its own token).
TEST_F(RobotLinkTest, AChainsResultFinishesEveryTaskAndAFailureHandsBackTheRest) {
    FakeRobot robot(*link_, "api-test-robot-chain");
    robot.send(hello(robot.id(), 95.0));
    ASSERT_TRUE(robot.next());

    const auto ids = submit_chain();
    ASSERT_EQ(ids.size(), 3u);
    robot.send(task_request(robot.id(), 95.0));
    auto msg = robot.next();
    ASSERT_TRUE(msg && msg->has_goal()) << (msg ? msg->DebugString() : "closed");
    ASSERT_THAT(msg->goal().task_ids(), ::testing::ElementsAreArray(ids));
    auto seq = robot.send(result(msg->goal(), msg->goal().attempt_token(), true));
    ASSERT_TRUE(robot.next(seq));
    for (auto id : ids) EXPECT_EQ(get(id).status(), v1::TASK_STATUS_RAN_TO_COMPLETION) << id;

    // Failing at the second goal: the first is done, the second and third go back to the queue.
    const auto more = submit_chain();
    ASSERT_EQ(more.size(), 3u);
    robot.send(task_request(robot.id(), 95.0));
    msg = robot.next();
    ASSERT_TRUE(msg && msg->has_goal()) << (msg ? msg->DebugString() : "closed");
    ASSERT_THAT(msg->goal().task_ids(), ::testing::ElementsAreArray(more));
    auto failed = result(msg->goal(), msg->goal().attempt_token(), false);
    failed.mutable_result()->set_goals_reached(1);
    failed.mutable_result()->set_description("door closed");
    seq = robot.send(failed);
    ASSERT_TRUE(robot.next(seq));
    EXPECT_EQ(get(more[0]).status(), v1::TASK_STATUS_RAN_TO_COMPLETION);
    const auto second = get(more[1]);
    EXPECT_EQ(second.status(), v1::TASK_STATUS_PENDING);
    EXPECT_EQ(second.last_error(), "door closed");
    const auto third = get(more[2]);
    EXPECT_EQ(third.status(), v1::TASK_STATUS_PENDING);
    EXPECT_THAT(third.last_error(), ::testing::HasSubstr("not attempted"));
    EXPECT_TRUE(robot.finish().ok());
    cancel_all_pending();
}

// Canceling the middle task of a chain a robot is running: the robot is told to stop both it
// and the task after it (canceled with it), the first goes back to the queue when the robot
// reports its stopped assignment (before, the robot's "canceled" ended every task of it).
TEST_F(RobotLinkTest, CancelingAChainTaskStopsTheRestAndHandsBackTheUnreachedFirst) {
    const auto chain = submit_chain();
    ASSERT_EQ(chain.size(), 3u);
    FakeRobot robot(*link_, "api-test-robot-chain-cancel");
    robot.send(hello(robot.id(), 95.0));
    ASSERT_TRUE(robot.next());
    robot.send(task_request(robot.id(), 95.0));
    auto msg = robot.next();
    ASSERT_TRUE(msg && msg->has_goal()) << (msg ? msg->DebugString() : "closed");
    ASSERT_EQ(msg->goal().task_ids_size(), 3);

    v1::CancelTaskRequest cancel;
    cancel.set_id(chain[1]);
    v1::Task out;
    ASSERT_TRUE(tasks_->CancelTask(context().get(), cancel, &out).ok());
    auto told = robot.next();
    ASSERT_TRUE(told && told->has_cancel()) << (told ? told->DebugString() : "closed");
    EXPECT_THAT(told->cancel().task_ids(),
                ::testing::ElementsAre(chain[1], chain[2]));
    EXPECT_EQ(get(chain[2]).status(), v1::TASK_STATUS_CANCELED);

    auto stopped = result(msg->goal(), msg->goal().attempt_token(), false);
    stopped.mutable_result()->set_description("canceled");
    stopped.mutable_result()->set_goals_reached(0);
    const auto seq = robot.send(stopped);
    ASSERT_TRUE(robot.next(seq));
    const auto first = get(chain[0]);
    EXPECT_EQ(first.status(), v1::TASK_STATUS_PENDING);
    EXPECT_THAT(first.last_error(), ::testing::HasSubstr("not attempted"));
    EXPECT_EQ(get(chain[1]).status(), v1::TASK_STATUS_CANCELED);
    EXPECT_EQ(get(chain[2]).status(), v1::TASK_STATUS_CANCELED);
    EXPECT_TRUE(robot.finish().ok());
    cancel_all_pending();
}

TEST_F(RobotLinkTest, CancelingARunningTaskTellsTheRobotAndAReconnectKeepsHeldTasks) {
    const auto task = submit(15.0, 15.0);  // room 11
    std::int64_t token = 0;
    {
        FakeRobot robot(*link_, "api-test-robot-4");
        robot.send(hello(robot.id(), 90.0));
        ASSERT_TRUE(robot.next());
        robot.send(task_request(robot.id(), 90.0));
        auto goal = robot.next();
        ASSERT_TRUE(goal && goal->has_goal()) << (goal ? goal->DebugString() : "closed");
        ASSERT_EQ(goal->goal().task_ids(0), task.id());
        token = goal->goal().attempt_token();
        EXPECT_TRUE(robot.finish().ok());
    }
    // Reconnecting while holding the task: the server confirms it.
    FakeRobot robot(*link_, "api-test-robot-4");
    auto h = hello(robot.id(), 88.0);
    h.mutable_hello()->add_held_task_ids(task.id());
    robot.send(h);
    auto welcome = robot.next();
    ASSERT_TRUE(welcome && welcome->has_welcome());
    EXPECT_THAT(welcome->welcome().held_task_ids(), ::testing::ElementsAre(task.id()));
    EXPECT_EQ(get(task.id()).status(), v1::TASK_STATUS_RUNNING);

    v1::CancelTaskRequest req;
    req.set_id(task.id());
    req.set_reason("changed my mind");
    v1::Task out;
    auto st = tasks_->CancelTask(context().get(), req, &out);
    ASSERT_TRUE(st.ok()) << st.error_message();
    auto cancel = robot.next();
    ASSERT_TRUE(cancel && cancel->has_cancel()) << (cancel ? cancel->DebugString() : "closed");
    EXPECT_THAT(cancel->cancel().task_ids(), ::testing::ElementsAre(task.id()));
    EXPECT_EQ(cancel->cancel().reason(), "changed my mind");

    // The robot confirms; whatever the status became, a later success does not resurrect it.
    v1::RobotMessage done;
    done.mutable_result()->add_task_ids(task.id());
    done.mutable_result()->set_type(v1::TASK_TYPE_EXECUTE);
    done.mutable_result()->set_succeeded(true);
    done.mutable_result()->set_attempt_token(token);
    const auto seq = robot.send(done);
    ASSERT_TRUE(robot.next(seq));
    EXPECT_EQ(get(task.id()).status(), v1::TASK_STATUS_CANCELED);
    EXPECT_TRUE(robot.finish().ok());
}

TEST_F(RobotLinkTest, ATaskIsNotHandedOutBeforeItsEarliestStart) {
    v1::SubmitTaskRequest req;
    req.mutable_target()->set_x(9.0);
    req.mutable_target()->set_y(15.0);
    req.set_priority(4);
    *req.mutable_earliest_start() = google::protobuf::util::TimeUtil::GetCurrentTime() +
                                    google::protobuf::util::TimeUtil::SecondsToDuration(3600);
    v1::Task task;
    auto st = tasks_->SubmitTask(context().get(), req, &task);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_TRUE(task.has_earliest_start());

    FakeRobot robot(*link_, "api-test-robot-5");
    robot.send(hello(robot.id(), 90.0));
    ASSERT_TRUE(robot.next());
    robot.send(task_request(robot.id(), 90.0));
    auto msg = robot.next();
    ASSERT_TRUE(msg);
    EXPECT_TRUE(msg->has_no_task()) << msg->DebugString();
    EXPECT_GT(msg->no_task().retry_after_seconds(), 0.0);
    EXPECT_EQ(get(task.id()).status(), v1::TASK_STATUS_PENDING);
    EXPECT_TRUE(robot.finish().ok());
}

TEST_F(RobotLinkTest, RobotsAskingAtOnceGetDistinctTasksWithoutLosingRaces) {
    // Eight robots at the same spot ask at the same moment for eight equal tasks: every
    // decision, made in parallel, ranks the same task first. Each must still get its own task,
    // and through the reservations none may lose a claim race on this one server: exactly one
    // claim transaction per robot.
    constexpr int kRobots = 8;
    std::set<std::int64_t> submitted;
    for (int i = 0; i < kRobots; ++i) submitted.insert(submit(9.0, 4.0).id());
    const std::string claims = "roomwise_task_request_stage_seconds_count{stage=\"claim\"}";
    const double claims_before = scrape(claims);
    ASSERT_GE(claims_before, 0.0);
    std::vector<std::unique_ptr<FakeRobot>> robots;
    for (int i = 0; i < kRobots; ++i) {
        robots.push_back(std::make_unique<FakeRobot>(*link_, "api-test-herd-" + std::to_string(i)));
        robots.back()->send(hello(robots.back()->id(), 90.0));
        ASSERT_TRUE(robots.back()->next());  // Welcome
    }
    std::barrier start(kRobots);
    std::vector<std::optional<v1::ServerMessage>> answers(kRobots);
    std::vector<std::thread> threads;
    for (int i = 0; i < kRobots; ++i) {
        threads.emplace_back([&, i] {
            start.arrive_and_wait();
            robots[i]->send(task_request(robots[i]->id(), 90.0));
            answers[i] = robots[i]->next();
        });
    }
    for (auto& t : threads) t.join();
    std::map<std::int64_t, int> handed_out;
    for (int i = 0; i < kRobots; ++i) {
        ASSERT_TRUE(answers[i]) << "robot " << i;
        ASSERT_TRUE(answers[i]->has_goal()) << answers[i]->DebugString();
        ASSERT_EQ(answers[i]->goal().task_ids_size(), 1);
        ++handed_out[answers[i]->goal().task_ids(0)];
    }
    EXPECT_EQ(handed_out.size(), static_cast<std::size_t>(kRobots));
    for (const auto& [id, n] : handed_out) {
        EXPECT_EQ(n, 1) << "task " << id;
        EXPECT_TRUE(submitted.contains(id)) << "task " << id;
        EXPECT_EQ(get(id).status(), v1::TASK_STATUS_RUNNING);
    }
    EXPECT_EQ(scrape(claims) - claims_before, kRobots);
    for (int i = 0; i < kRobots; ++i) {
        const auto& g = answers[i]->goal();
        const auto seq = robots[i]->send(result(g, g.attempt_token(), true));
        ASSERT_TRUE(robots[i]->next(seq));
        EXPECT_TRUE(robots[i]->finish().ok());
    }
}

TEST_F(RobotLinkTest, FirstMessageNotHelloEndsTheStreamWithFailedPrecondition) {
    FakeRobot robot(*link_, "api-test-robot-2");
    robot.send(task_request(robot.id(), 50.0));
    EXPECT_FALSE(robot.next());
    const auto st = robot.finish();
    EXPECT_EQ(st.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
    EXPECT_THAT(st.error_message(), ::testing::HasSubstr("Hello"));
}

/// The robot `id` as ListRobots shows it; fails the test when it is not listed.
v1::Robot listed_robot(v1::EnvironmentService::Stub& env, const std::string& id) {
    v1::ListRobotsResponse resp;
    auto st = env.ListRobots(context().get(), {}, &resp);
    EXPECT_TRUE(st.ok()) << st.error_message();
    for (const auto& r : resp.robots()) {
        if (r.id() == id) return r;
    }
    ADD_FAILURE() << "robot " << id << " not listed";
    return {};
}

v1::RobotFactsheet vda_factsheet(const std::string& serial, double speed_mps) {
    v1::RobotFactsheet f;
    f.set_protocol("VDA 5050");
    f.set_protocol_version("2.1.0");
    f.set_manufacturer("acme");
    f.set_serial_number(serial);
    f.set_series_name("carrier-s");
    f.set_agv_kinematic("DIFF");
    f.set_agv_class("CARRIER");
    f.set_max_speed_mps(speed_mps);
    f.add_localization_types("NATURAL");
    f.add_supported_actions("roomwise.senseDoor");
    f.add_supported_actions("cancelOrder");
    return f;
}

TEST_F(RobotLinkTest, AFactsheetInHelloAndLaterUpdatesAreShownOnTheRobot) {
    const std::string id = "api-test-factsheet";
    {
        FakeRobot robot(*link_, id);
        auto h = hello(id, 80.0);
        *h.mutable_hello()->mutable_factsheet() = vda_factsheet("sn-7", 1.5);
        h.mutable_hello()->mutable_factsheet()->mutable_received_at()->set_seconds(1);  // ignored
        const auto hello_seq = robot.send(h);
        auto ack = robot.next(hello_seq);
        ASSERT_TRUE(ack && ack->ack().ok()) << (ack ? ack->ack().error() : "no ack");
        auto r = listed_robot(*env_, id);
        ASSERT_TRUE(r.has_factsheet());
        EXPECT_EQ(r.factsheet().manufacturer(), "acme");
        EXPECT_EQ(r.factsheet().serial_number(), "sn-7");
        EXPECT_EQ(r.factsheet().agv_kinematic(), "DIFF");
        EXPECT_DOUBLE_EQ(r.factsheet().max_speed_mps(), 1.5);
        EXPECT_FALSE(r.factsheet().has_max_load_kg());
        EXPECT_THAT(r.factsheet().supported_actions(),
                    ::testing::ElementsAre("roomwise.senseDoor", "cancelOrder"));
        EXPECT_GT(r.factsheet().received_at().seconds(), 1);  // the server's time

        // A later factsheet (a VDA 5050 one that arrived after the connection) replaces it.
        v1::RobotMessage update;
        *update.mutable_factsheet() = vda_factsheet("sn-7", 0.8);
        update.mutable_factsheet()->set_agv_kinematic("OMNI");
        const auto update_seq = robot.send(update);
        ack = robot.next(update_seq);
        ASSERT_TRUE(ack && ack->ack().ok()) << (ack ? ack->ack().error() : "no ack");
        r = listed_robot(*env_, id);
        EXPECT_EQ(r.factsheet().agv_kinematic(), "OMNI");
        EXPECT_DOUBLE_EQ(r.factsheet().max_speed_mps(), 0.8);

        // An invalid one is refused naming the field; the stored one stays, the stream too.
        v1::RobotMessage bad;
        *bad.mutable_factsheet() = vda_factsheet("sn-7", -1.0);
        const auto bad_seq = robot.send(bad);
        ack = robot.next(bad_seq);
        ASSERT_TRUE(ack);
        EXPECT_FALSE(ack->ack().ok());
        EXPECT_THAT(ack->ack().error(), ::testing::HasSubstr("factsheet.max_speed_mps"));
        EXPECT_DOUBLE_EQ(listed_robot(*env_, id).factsheet().max_speed_mps(), 0.8);
        EXPECT_TRUE(robot.finish().ok());
    }
    // A Hello whose factsheet is invalid ends the stream, like any bad Hello.
    FakeRobot again(*link_, id);
    auto h = hello(id, 80.0);
    *h.mutable_hello()->mutable_factsheet() = vda_factsheet("sn-7", 1.0);
    h.mutable_hello()->mutable_factsheet()->set_series_name(std::string(300, 'x'));
    again.send(h);
    EXPECT_FALSE(again.next());
    const auto st = again.finish();
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), ::testing::HasSubstr("hello.factsheet.series_name"));
    // A robot that never sent one (Roomwise's own agent) shows none.
    FakeRobot plain(*link_, "api-test-no-factsheet");
    const auto plain_seq = plain.send(hello(plain.id(), 70.0));
    ASSERT_TRUE(plain.next(plain_seq));
    EXPECT_FALSE(listed_robot(*env_, plain.id()).has_factsheet());
    EXPECT_TRUE(plain.finish().ok());
}

TEST_F(RobotLinkTest, EmptyRobotIdIsInvalid) {
    FakeRobot robot(*link_, "");
    robot.send(hello("", 50.0));
    EXPECT_FALSE(robot.next());
    EXPECT_EQ(robot.finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

}  // namespace
}  // namespace roomwise::api::testing
