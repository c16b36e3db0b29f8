#pragma once

#include <cstddef>
#include <vector>

#include "absl/status/status.h"
#include "domain/task.hpp"
#include "roomwise/v1/robot_link.pb.h"

/// Checks on what robots send over RobotLink, before anything of a message is applied. A message
/// that fails is rejected whole: a bad Hello ends the stream with INVALID_ARGUMENT, any other
/// message is answered with Ack ok = false naming the field (a TaskRequest also with NoTask), and
/// the stream stays open. Batteries are percent, 0..100, as robot_link.proto says.
namespace roomwise::api {

/// Measurements per TaskFeedback (the agent sends at most 200).
inline constexpr std::size_t kMaxMeasurementsPerFeedback = 1024;
/// Task ids per TaskResult: a chain is at most 100 tasks (services::TaskSubmission).
inline constexpr std::size_t kMaxTasksPerResult = 100;
/// Task ids a reconnecting robot may say it still holds.
inline constexpr std::size_t kMaxHeldTasks = 1000;
/// A result's description becomes the task's last_error.
inline constexpr std::size_t kMaxResultDescriptionBytes = 4096;

/// OK, or INVALID_ARGUMENT naming the first field out of range ("feedback.battery must be ...").
[[nodiscard]] absl::Status validate_robot_message(const v1::RobotMessage& m);

/// What the server answers a message that failed `validate_robot_message` (not a Hello: that ends
/// the stream): NoTask with the reason for a TaskRequest, then an Ack ok = false with the error.
[[nodiscard]] std::vector<v1::ServerMessage> rejection_replies(const v1::RobotMessage& m,
                                                               const absl::Status& error);

}  // namespace roomwise::api
