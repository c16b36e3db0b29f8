#include "robot_agent/robot_core.hpp"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "domain/time.hpp"

namespace roomwise::agent {
namespace {

// A path waypoint this close to a goal is the goal.
constexpr double kGoalSnapM = 0.25;

// The point of segment a-b closest to p.
domain::Point2 project(domain::Point2 p, domain::Point2 a, domain::Point2 b) {
    const double dx = b.x_m - a.x_m;
    const double dy = b.y_m - a.y_m;
    const double len2 = dx * dx + dy * dy;
    if (len2 <= 0.0) return a;
    const double t = std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2, 0.0, 1.0);
    return {a.x_m + t * dx, a.y_m + t * dy};
}

// Insert a door check into `leg` (the points driven after `from`) where it passes `door`.
// Returns false when the leg never comes within `radius_m`.
bool insert_door_check(std::vector<RoutePoint>& leg, domain::Point2 from, domain::Point2 door,
                       int door_id, double radius_m) {
    double best = radius_m;
    std::size_t best_index = leg.size();
    domain::Point2 best_point;
    domain::Point2 prev = from;
    for (std::size_t i = 0; i < leg.size(); ++i) {
        const auto q = project(door, prev, leg[i].point);
        const double d = domain::distance_m(q, door);
        if (d <= best) {
            best = d;
            best_index = i;
            best_point = q;
        }
        prev = leg[i].point;
    }
    if (best_index == leg.size()) return false;
    if (domain::distance_m(best_point, leg[best_index].point) < 1e-6 && leg[best_index].goal_index < 0) {
        leg[best_index].door_check = door_id;
    } else {
        leg.insert(leg.begin() + static_cast<std::ptrdiff_t>(best_index), RoutePoint{best_point, -1, door_id});
    }
    return true;
}

}  // namespace

std::vector<RoutePoint> build_route(const TaskAssignment& task, domain::Pose2 start,
                                    const std::map<int, domain::Point2>& door_points,
                                    double door_pass_radius_m) {
    std::vector<RoutePoint> route;
    const bool check_doors = task.kind != TaskKind::kGather;
    std::size_t cursor = 0;
    domain::Point2 from = start.position();
    int previous_door = 0;
    for (std::size_t g = 0; g < task.goals.size(); ++g) {
        const auto& goal = task.goals[g];
        std::vector<RoutePoint> leg;
        if (cursor < task.path.size()) {
            // Cut the path at the first waypoint at the goal, else at the one closest to it.
            std::size_t cut = task.path.size();
            std::size_t closest = cursor;
            for (std::size_t j = cursor; j < task.path.size(); ++j) {
                const double d = domain::distance_m(task.path[j], goal.point);
                if (d <= kGoalSnapM) {
                    cut = j;
                    break;
                }
                if (d < domain::distance_m(task.path[closest], goal.point)) closest = j;
            }
            const bool snapped = cut < task.path.size();
            if (!snapped) cut = closest;
            for (std::size_t j = cursor; j < cut; ++j) leg.push_back({task.path[j], -1, 0});
            if (!snapped) leg.push_back({task.path[cut], -1, 0});
            cursor = cut + 1;
        }
        leg.push_back({goal.point, static_cast<int>(g), 0});
        const int door = goal.door_id;
        if (check_doors && door != 0 && door != previous_door) {
            if (auto it = door_points.find(door); it != door_points.end()) {
                const bool passes = insert_door_check(leg, from, it->second, door, door_pass_radius_m);
                // Without a planned path the robot drives via the door's point.
                if (!passes && task.path.empty()) {
                    leg.insert(leg.begin(), RoutePoint{it->second, -1, door});
                }
            }
        }
        previous_door = door;
        from = goal.point;
        route.insert(route.end(), leg.begin(), leg.end());
    }
    return route;
}

RobotCore::RobotCore(RobotConfig config, domain::Pose2 start, double battery_pct,
                     uint64_t first_measurement_id)
    : config_(std::move(config)),
      follower_(config_.motion, start),
      battery_pct_(std::clamp(battery_pct, 0.0, 100.0)),
      sensing_(config_.sensing),
      outbox_(first_measurement_id, config_.measurement_resend_after) {}

void RobotCore::set_doors(std::vector<DoorReading> doors) {
    doors_.clear();
    for (auto& d : doors) doors_[d.door_id] = d;
    ++doors_generation_;
}

void RobotCore::clear_doors() {
    doors_.clear();
    ++doors_generation_;
}

absl::Status RobotCore::assign(TaskAssignment task, domain::Timestamp now) {
    if (task_) {
        return absl::FailedPreconditionError(
            absl::StrCat("robot ", config_.robot_id, " is already running task ", current_task_id()));
    }
    if (task.goals.empty()) {
        return absl::InvalidArgumentError(absl::StrCat("task goal with ids [",
                                                       task.task_ids.empty() ? 0 : task.task_ids[0],
                                                       "...] has no goals"));
    }
    std::map<int, domain::Point2> door_points = config_.door_points;
    for (const auto& [id, d] : doors_) door_points[id] = d.position;
    route_ = build_route(task, follower_.pose(), door_points, config_.door_pass_radius_m);
    std::vector<domain::Point2> points;
    points.reserve(route_.size());
    for (const auto& r : route_) points.push_back(r.point);
    const auto own_estimate = TrajectoryFollower::duration_of(config_.motion, follower_.pose(), points);
    domain::Seconds expected = own_estimate;
    if (const auto& last = task.goals.back().expected_arrival; last && *last > now) {
        expected = std::max(expected, domain::Seconds(*last - now));
    }
    follower_.set_route(std::move(points));
    timer_.emplace(config_.timer, now, expected);
    task_ = std::move(task);
    route_done_ = 0;
    goals_reached_ = 0;
    progress_ = 0.0;
    trip_ = {};
    at_goal_.clear();
    phase_ = Phase::kMoving;
    charge_call_.reset();
    return absl::OkStatus();
}

bool RobotCore::cancel(const std::vector<int64_t>& task_ids, const std::string& /*reason*/) {
    if (!task_) return false;
    const bool ours = std::any_of(task_ids.begin(), task_ids.end(), [&](int64_t id) {
        return std::find(task_->task_ids.begin(), task_->task_ids.end(), id) != task_->task_ids.end();
    });
    if (!ours) return false;
    finish(false, "canceled");
    return true;
}

void RobotCore::drop_task() {
    follower_.stop();
    task_.reset();
    timer_.reset();
    charge_call_.reset();
    phase_ = Phase::kIdle;
}

void RobotCore::charging_progress(double battery_pct) {
    if (phase_ == Phase::kCharging) battery_pct_ = std::clamp(battery_pct, 0.0, 100.0);
}

void RobotCore::charging_finished(bool ok, const std::string& error) {
    if (phase_ != Phase::kCharging) return;
    if (ok) {
        finish(true, "succeeded");
    } else {
        finish(false, absl::StrCat("charging failed: ", error));
    }
}

void RobotCore::step(domain::Seconds dt, domain::Timestamp now) {
    if (dt.count() <= 0.0) {
        sense(now);
        return;
    }
    // Sub-steps so that at a high clock speed the robot still senses each door it passes and
    // stops exactly at a closed door.
    domain::Seconds left = dt;
    while (left.count() > 1e-12) {
        const domain::Seconds sub = std::min(left, config_.max_substep);
        left -= sub;
        substep(sub, domain::add(now, -left));
    }
}

void RobotCore::substep(domain::Seconds dt, domain::Timestamp now) {
    domain::Seconds left = dt;
    while (phase_ == Phase::kMoving && !blocked_ && battery_pct_ > 0.0 && left.count() > 1e-12) {
        const auto before = follower_.next_index();
        // Never drive further than the battery lasts: the robot stops where it runs empty.
        const double worst_pct_per_s = std::max(config_.battery.w_position_pct_per_m * config_.motion.speed_mps,
                                                config_.battery.w_angle_pct_per_rad * config_.motion.turn_rate_radps);
        const domain::Seconds affordable =
            worst_pct_per_s > 0.0 ? domain::Seconds{battery_pct_ / worst_pct_per_s} : left;
        const auto moved = follower_.step(std::min(left, affordable));
        left -= moved.used;
        const double drain = config_.battery.drain_pct(moved.distance_m, moved.rotation_rad);
        add_odometry(moved, std::min(drain, battery_pct_));
        battery_pct_ = battery_pct_ - drain < 1e-9 ? 0.0 : battery_pct_ - drain;
        progress_ += moved.distance_m + moved.rotation_rad;
        for (auto i = before; i < follower_.next_index() && phase_ == Phase::kMoving; ++i) {
            on_waypoint_reached(i, now);
        }
        if (moved.used.count() <= 0.0 && !moved.reached_waypoint) break;
    }
    sense(now);
    if (phase_ == Phase::kMoving && timer_) {
        if (auto failure = timer_->check(now, progress_, battery_pct_)) {
            follower_.stop();
            finish(false, *failure);
        }
    }
}

void RobotCore::on_waypoint_reached(std::size_t index, domain::Timestamp now) {
    if (index >= route_.size()) return;
    route_done_ = index + 1;
    const auto& point = route_[index];
    if (point.door_check != 0) {
        sense(now);
        // An unknown door state (no broadcast) lets the robot in: it cannot see a closed door.
        if (auto it = doors_.find(point.door_check); it != doors_.end() && !it->second.open) {
            follower_.stop();
            finish(false, "door closed");
            return;
        }
    }
    if (point.goal_index < 0) return;
    goals_reached_ = point.goal_index + 1;
    while (at_goal_.size() < static_cast<std::size_t>(goals_reached_)) at_goal_.push_back(trip_);
    if (goals_reached_ < static_cast<int>(task_->goals.size())) return;
    switch (task_->kind) {
        case TaskKind::kExecute:
            finish(true, "succeeded");
            break;
        case TaskKind::kGather: {
            const int door = task_->door_id != 0 ? task_->door_id : task_->goals.back().door_id;
            auto it = doors_.find(door);
            if (it == doors_.end()) {
                finish(false, absl::StrCat("no sensor reading for door ", door));
                break;
            }
            // The task's purpose: a fresh measurement of this door, whatever the de-duplication.
            outbox_.add({door, now, it->second.open});
            finish(true, "succeeded");
            break;
        }
        case TaskKind::kCharging:
            phase_ = Phase::kCharging;
            charge_call_ = ChargeCall{task_->station_id, battery_pct_, task_->charge_to_pct};
            break;
    }
}

void RobotCore::add_odometry(const MotionStep& moved, double drain_pct) {
    trip_ += Odometry{moved.distance_m, moved.rotation_rad, drain_pct, moved.used.count()};
}

void RobotCore::sense(domain::Timestamp now) {
    for (const auto& obs : sensing_.observe(follower_.pose().position(), now, doors_, doors_generation_)) {
        outbox_.add(obs);
    }
}

void RobotCore::finish(bool succeeded, std::string description) {
    if (!task_) return;
    outcome_ = TaskOutcome{task_->task_ids, task_->kind, succeeded, std::move(description),
                           task_->attempt_token, goals_reached_,
                           split_by_task(trip_, at_goal_, task_->task_ids.size())};
    drop_task();
}

std::optional<TaskOutcome> RobotCore::take_outcome() {
    auto out = std::move(outcome_);
    outcome_.reset();
    return out;
}

std::optional<ChargeCall> RobotCore::take_charge_call() {
    auto out = std::move(charge_call_);
    charge_call_.reset();
    return out;
}

int64_t RobotCore::current_task_id() const {
    if (!task_ || task_->goals.empty()) return 0;
    const auto i = std::min<std::size_t>(static_cast<std::size_t>(goals_reached_), task_->goals.size() - 1);
    return task_->goals[i].task_id != 0 ? task_->goals[i].task_id
                                        : (task_->task_ids.empty() ? 0 : task_->task_ids.front());
}

std::vector<int64_t> RobotCore::held_task_ids() const {
    return task_ ? task_->task_ids : std::vector<int64_t>{};
}

}  // namespace roomwise::agent
