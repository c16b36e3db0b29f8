#pragma once

#include <vector>

namespace roomwise::agent {

/// What a stretch of driving cost, as the robot measures it: distance, absolute rotation,
/// battery by thesis eq. 3.1 with the robot's true weights (percent of a full battery) and the
/// simulated time spent moving or turning.
struct Odometry {
    double distance_m = 0.0;
    double rotation_rad = 0.0;
    double energy_pct = 0.0;
    double drive_s = 0.0;

    Odometry& operator+=(const Odometry& o) {
        distance_m += o.distance_m;
        rotation_rad += o.rotation_rad;
        energy_pct += o.energy_pct;
        drive_s += o.drive_s;
        return *this;
    }
    friend Odometry operator-(Odometry a, const Odometry& b) {
        a.distance_m -= b.distance_m;
        a.rotation_rad -= b.rotation_rad;
        a.energy_pct -= b.energy_pct;
        a.drive_s -= b.drive_s;
        return a;
    }
};

/// Splits one attempt's odometry over its `task_count` tasks (a large task's goals in order):
/// `at_goal[i]` is the trip's total when goal i was reached. Task i gets the driving from goal
/// i - 1 (the start for the first) to goal i; the first task whose goal was not reached gets the
/// rest of the trip (where the attempt failed); later tasks get zero. When every goal was
/// reached, driving after the last goal counts to the last task.
[[nodiscard]] std::vector<Odometry> split_by_task(const Odometry& trip,
                                                  const std::vector<Odometry>& at_goal,
                                                  std::size_t task_count);

}  // namespace roomwise::agent
