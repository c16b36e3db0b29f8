// Hostile robots on the RobotLink stream: bad batteries and poses, forged and stale results,
// unknown ids, floods.
#include <chrono>
#include <cmath>
#include <limits>

#include "hostile_fixture.hpp"

namespace roomwise::api::testing {
namespace {

using Code = grpc::StatusCode;
using ::testing::HasSubstr;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using HostileRobotLinkTest = HostileTest;

TEST_F(HostileRobotLinkTest, HelloWithBadIdentityOrBatteryEndsTheStream) {
    const std::pair<std::string, double> hellos[] = {{"", 50.0},
                                                     {std::string(129, 'r'), 50.0},
                                                     {std::string("robot\0evil", 10), 50.0},
                                                     {"robot\nwith newline", 50.0},
                                                     {"hostile-bad-battery", kNaN},
                                                     {"hostile-bad-battery", -1.0},
                                                     {"hostile-bad-battery", 100.5},
                                                     {"hostile-bad-battery", kInf}};
    for (const auto& [id, battery] : hellos) {
        RawRobot r(*link_, id);
        r.send(hello_message(id, battery));
        auto m = r.next();
        EXPECT_FALSE(m.has_value()) << "got " << m->DebugString();
        const auto st = r.finish();
        EXPECT_EQ(st.error_code(), Code::INVALID_ARGUMENT) << st.error_message();
        EXPECT_THAT(st.error_message(), HasSubstr("hello."));
    }
    // A pose that is no pose.
    RawRobot p(*link_, "hostile-bad-pose");
    auto h = hello_message(p.id(), 50.0);
    h.mutable_hello()->mutable_pose()->set_x(kNaN);
    p.send(h);
    EXPECT_FALSE(p.next().has_value());
    expect_grpc_error(p.finish(), Code::INVALID_ARGUMENT, "hello.pose");
    // None of them registered as a robot.
    v1::ListRobotsResponse robots;
    ASSERT_TRUE(env_->ListRobots(context().get(), {}, &robots).ok());
    for (const auto& r : robots.robots()) {
        EXPECT_THAT(r.id(), ::testing::Not(HasSubstr("hostile-bad"))) << r.id();
        EXPECT_THAT(r.id(), ::testing::Not(HasSubstr("robot")));
    }
    expect_still_serving();
}

TEST_F(HostileRobotLinkTest, BadMessagesAreRejectedWithAnAckAndNothingApplied) {
    const auto task = submit_ok(kRoom2X, kRoom2Y);
    RawRobot robot(*link_, "hostile-robot-msgs");
    ASSERT_TRUE(robot.connect());
    // A task request with a battery outside 0..100 or a bad pose gets no task, with the reason.
    for (double b : {kNaN, -5.0, 150.0, kInf}) {
        robot.send(task_request_message(b));
        auto m = robot.next();
        ASSERT_TRUE(m && m->has_no_task()) << (m ? m->DebugString() : "closed");
        EXPECT_THAT(m->no_task().reason(), HasSubstr("task_request.battery"));
    }
    EXPECT_EQ(get_task(task.id()).status(), v1::TASK_STATUS_PENDING);
    // State, feedback and results with out-of-range values: Ack ok=false naming the field.
    auto expect_rejected = [&](v1::RobotMessage m, const std::string& field) {
        const auto seq = robot.send(std::move(m));
        auto ack = robot.next(seq);
        ASSERT_TRUE(ack && ack->has_ack()) << field;
        EXPECT_FALSE(ack->ack().ok()) << field;
        EXPECT_THAT(ack->ack().error(), HasSubstr(field));
    };
    v1::RobotMessage state;
    state.mutable_state()->set_battery(101.0);
    expect_rejected(state, "state.battery");
    state.mutable_state()->set_battery(50.0);
    state.mutable_state()->mutable_pose()->set_yaw(kInf);
    expect_rejected(state, "state.pose");
    v1::RobotMessage fb;
    fb.mutable_feedback()->set_battery(kNaN);
    expect_rejected(fb, "feedback.battery");
    fb.mutable_feedback()->set_battery(50.0);
    // A bad measurement is refused on its own (named in rejected_measurements, the Ack ok):
    // the rest of its message is applied.
    auto expect_measurement_rejected = [&](v1::RobotMessage m, const std::string& reason,
                                           const std::string& text) {
        const auto seq = robot.send(std::move(m));
        auto ack = robot.next(seq);
        ASSERT_TRUE(ack && ack->has_ack()) << reason;
        EXPECT_TRUE(ack->ack().ok()) << reason;
        ASSERT_EQ(ack->ack().rejected_measurements_size(), 1) << reason;
        EXPECT_EQ(ack->ack().rejected_measurements(0).reason(), reason);
        EXPECT_THAT(ack->ack().rejected_measurements(0).message(), HasSubstr(text));
        EXPECT_EQ(ack->ack().measurement_ids_size(), 0);
    };
    auto* meas = fb.mutable_feedback()->add_measurements();
    meas->set_door_id(1);
    meas->set_measurement_id(1);
    meas->mutable_measured_at()->set_seconds(std::numeric_limits<std::int64_t>::max());
    expect_measurement_rejected(fb, "bad_time", "measured_at");
    meas->mutable_measured_at()->set_seconds(1'700'000'000);
    meas->mutable_measured_at()->set_nanos(-1);
    expect_measurement_rejected(fb, "bad_time", "measured_at");
    meas->mutable_measured_at()->set_nanos(0);
    meas->set_door_id(-1);
    expect_measurement_rejected(fb, "unknown_door", "door_id -1");
    v1::RobotMessage res;
    res.mutable_result()->add_task_ids(task.id());
    res.mutable_result()->set_succeeded(true);
    res.mutable_result()->set_battery(-3.0);
    expect_rejected(res, "result.battery");
    res.mutable_result()->set_battery(50.0);
    for (int i = 0; i < 5000; ++i) res.mutable_result()->add_task_ids(task.id());
    expect_rejected(res, "result.task_ids");
    EXPECT_EQ(get_task(task.id()).status(), v1::TASK_STATUS_PENDING);
    // The stream still works: the robot gets the task at a sane battery.
    auto goal = robot.request_task(60.0);
    ASSERT_TRUE(goal.has_value());
    EXPECT_EQ(goal->task_ids(0), task.id());
    robot.send(result_message(*goal, goal->attempt_token(), true));
    EXPECT_TRUE(robot.finish().ok());
    EXPECT_EQ(get_task(task.id()).status(), v1::TASK_STATUS_RAN_TO_COMPLETION);
    expect_still_serving();
}

TEST_F(HostileRobotLinkTest, ForgedStaleAndUnknownResultsDoNotChangeTasks) {
    const auto task = submit_ok(kRoom2X, kRoom2Y);
    RawRobot owner(*link_, "hostile-owner");
    ASSERT_TRUE(owner.connect());
    // The task request names another robot: the stream's identity counts, not the claim.
    auto req = task_request_message(60.0);
    req.mutable_task_request()->set_robot_id("hostile-thief");
    owner.send(req);
    auto m = owner.next();
    ASSERT_TRUE(m && m->has_goal()) << (m ? m->DebugString() : "closed");
    const auto goal = m->goal();
    ASSERT_EQ(goal.task_ids(0), task.id());
    EXPECT_EQ(get_task(task.id()).robot_id(), "hostile-owner");

    // Another robot sends a result for it, with the right attempt token (tokens are sequence
    // numbers: guessable). The task is not its own: ignored.
    RawRobot thief(*link_, "hostile-thief");
    ASSERT_TRUE(thief.connect());
    auto seq = thief.send(result_message(goal, goal.attempt_token(), false));
    ASSERT_TRUE(thief.next(seq).has_value());
    auto t = get_task(task.id());
    EXPECT_EQ(t.status(), v1::TASK_STATUS_RUNNING);
    EXPECT_EQ(t.robot_id(), "hostile-owner");
    EXPECT_EQ(t.attempts(), task.attempts());
    // Its feedback cannot renew or touch the owner's task either; a cancel of it is a user's.
    // Results for tasks that do not exist are dropped.
    v1::TaskGoal nothing;
    nothing.add_task_ids(987654321);
    nothing.add_task_ids(-1);
    seq = thief.send(result_message(nothing, 1, true));
    ASSERT_TRUE(thief.next(seq).has_value());
    EXPECT_TRUE(thief.finish().ok());

    // The owner with a stale token (an earlier attempt) and a forged one: ignored.
    for (auto token : {goal.attempt_token() - 1, goal.attempt_token() + 1000, std::int64_t{0}}) {
        seq = owner.send(result_message(goal, token, false));
        ASSERT_TRUE(owner.next(seq).has_value());
        EXPECT_EQ(get_task(task.id()).status(), v1::TASK_STATUS_RUNNING);
    }
    // The real result still counts.
    seq = owner.send(result_message(goal, goal.attempt_token(), true));
    ASSERT_TRUE(owner.next(seq).has_value());
    EXPECT_EQ(get_task(task.id()).status(), v1::TASK_STATUS_RAN_TO_COMPLETION);
    // Sending it again changes nothing.
    seq = owner.send(result_message(goal, goal.attempt_token(), false));
    ASSERT_TRUE(owner.next(seq).has_value());
    EXPECT_EQ(get_task(task.id()).status(), v1::TASK_STATUS_RAN_TO_COMPLETION);
    EXPECT_TRUE(owner.finish().ok());
    expect_still_serving();
}

TEST_F(HostileRobotLinkTest, AFloodOfFeedbackIsAllAcknowledgedAndTheServerKeepsServing) {
    const auto measurements_before = count_measurements();
    RawRobot robot(*link_, "hostile-flood", 120);
    ASSERT_TRUE(robot.connect());
    constexpr int kMessages = 3000;
    const auto now_s = std::chrono::duration_cast<std::chrono::seconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                           .count();
    std::uint64_t last = 0;
    for (int i = 0; i < kMessages; ++i) {
        v1::RobotMessage m;
        auto* fb = m.mutable_feedback();
        fb->set_battery(60.0);
        fb->mutable_pose()->set_x(kCorridorX);
        fb->mutable_pose()->set_y(kCorridorY);
        if (i % 3 == 0) {  // every third carries a measurement, the rest are empty
            auto* meas = fb->add_measurements();
            meas->set_door_id(1);
            meas->set_open(i % 2 == 0);
            meas->set_measurement_id(static_cast<std::uint64_t>(i) + 1);
            // Within the last 31 days (older is refused as too_old).
            meas->mutable_measured_at()->set_seconds(now_s - 3600 + i);
        }
        last = robot.send(std::move(m));
    }
    // Every message is acknowledged, ok, the last one included.
    EXPECT_EQ(robot.count_acks_until(last), kMessages);
    // The server answered other clients meanwhile and afterwards.
    expect_still_serving();
    EXPECT_TRUE(robot.finish().ok());
    EXPECT_EQ(count_measurements(), measurements_before + (kMessages + 2) / 3);
}

}  // namespace
}  // namespace roomwise::api::testing
