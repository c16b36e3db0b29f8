#include "api/robot_message_validation.hpp"

#include <cmath>
#include <string>
#include <string_view>

#include "absl/strings/str_cat.h"
#include "api/request_validation.hpp"
#include "api/robot_factsheet_convert.hpp"

namespace roomwise::api {
namespace {

absl::string_view sv(std::string_view s) { return {s.data(), s.size()}; }

/// Poses beyond a kilometre from the origin are no building's.
constexpr double kMaxCoordinateM = 1e6;

absl::Status check_battery(double pct, std::string_view field) {
    if (!std::isfinite(pct) || pct < 0.0 || pct > 100.0) {
        return absl::InvalidArgumentError(
            absl::StrCat(sv(field), " must be a percentage 0..100, got ", pct));
    }
    return absl::OkStatus();
}

absl::Status check_pose(const v1::Pose& p, std::string_view field) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.yaw()) ||
        std::abs(p.x()) > kMaxCoordinateM || std::abs(p.y()) > kMaxCoordinateM) {
        return absl::InvalidArgumentError(
            absl::StrCat(sv(field), " must be finite with |x|, |y| <= ", kMaxCoordinateM,
                         " m, got (", p.x(), ", ", p.y(), ", ", p.yaw(), ")"));
    }
    return absl::OkStatus();
}

absl::Status check_count(int n, std::size_t max, std::string_view field) {
    if (static_cast<std::size_t>(n) > max) {
        return absl::InvalidArgumentError(
            absl::StrCat(sv(field), " holds ", n, " entries; at most ", max, " are allowed"));
    }
    return absl::OkStatus();
}

absl::Status check_hello(const v1::Hello& h) {
    if (auto st = validate_robot_id(h.robot_id(), "hello.robot_id"); !st.ok()) return st;
    if (auto st = check_battery(h.battery(), "hello.battery"); !st.ok()) return st;
    if (auto st = check_pose(h.pose(), "hello.pose"); !st.ok()) return st;
    if (auto st = check_count(h.held_task_ids_size(), kMaxHeldTasks, "hello.held_task_ids");
        !st.ok()) {
        return st;
    }
    if (h.has_factsheet()) return validate_factsheet(h.factsheet(), "hello.factsheet");
    return absl::OkStatus();
}

absl::Status check_feedback(const v1::TaskFeedback& f) {
    if (auto st = check_battery(f.battery(), "feedback.battery"); !st.ok()) return st;
    if (f.has_pose()) {
        if (auto st = check_pose(f.pose(), "feedback.pose"); !st.ok()) return st;
    }
    if (auto st = check_count(f.measurements_size(), kMaxMeasurementsPerFeedback,
                              "feedback.measurements");
        !st.ok()) {
        return st;
    }
    // Each measurement is decided on its own (RobotLinkService::on_feedback): one bad reading
    // must not keep the others out.
    return absl::OkStatus();
}

absl::Status check_result(const v1::TaskResult& r) {
    if (auto st = check_count(r.task_ids_size(), kMaxTasksPerResult, "result.task_ids"); !st.ok()) {
        return st;
    }
    if (r.goals_reached() < 0) {
        return absl::InvalidArgumentError(
            absl::StrCat("result.goals_reached must be >= 0, got ", r.goals_reached()));
    }
    if (auto st = validate_text(r.description(), "result.description", kMaxResultDescriptionBytes);
        !st.ok()) {
        return st;
    }
    if (auto st = check_battery(r.battery(), "result.battery"); !st.ok()) return st;
    if (r.has_pose()) return check_pose(r.pose(), "result.pose");
    return absl::OkStatus();
}

}  // namespace

absl::Status validate_robot_message(const v1::RobotMessage& m) {
    switch (m.body_case()) {
        case v1::RobotMessage::kHello:
            return check_hello(m.hello());
        case v1::RobotMessage::kTaskRequest: {
            const auto& r = m.task_request();
            if (auto st = check_battery(r.battery(), "task_request.battery"); !st.ok()) return st;
            return check_pose(r.pose(), "task_request.pose");
        }
        case v1::RobotMessage::kFeedback:
            return check_feedback(m.feedback());
        case v1::RobotMessage::kResult:
            return check_result(m.result());
        case v1::RobotMessage::kState: {
            const auto& s = m.state();
            if (auto st = check_battery(s.battery(), "state.battery"); !st.ok()) return st;
            return check_pose(s.pose(), "state.pose");
        }
        case v1::RobotMessage::kFactsheet:
            return validate_factsheet(m.factsheet(), "factsheet");
        case v1::RobotMessage::BODY_NOT_SET:
            return absl::OkStatus();  // acked, nothing to do
    }
    return absl::OkStatus();
}

std::vector<v1::ServerMessage> rejection_replies(const v1::RobotMessage& m,
                                                 const absl::Status& error) {
    std::vector<v1::ServerMessage> out;
    const std::string text(error.message());
    if (m.has_task_request()) {
        auto& no_task = out.emplace_back();
        no_task.mutable_no_task()->set_reason(absl::StrCat("invalid task request: ", text));
        no_task.mutable_no_task()->set_retry_after_seconds(5);
        no_task.mutable_no_task()->set_reply_to_seq(m.seq());  // the answer to that request
    }
    auto& ack = out.emplace_back();
    ack.mutable_ack()->set_seq(m.seq());
    ack.mutable_ack()->set_ok(false);
    ack.mutable_ack()->set_error(text);
    return out;
}

}  // namespace roomwise::api
