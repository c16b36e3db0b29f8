#pragma once

#include <optional>
#include <string>

#include "common/time.hpp"

namespace roomwise::agent {

struct NavigationTimerConfig {
    /// How often the timer looks at the navigation (simulated time).
    common::Seconds check_period{1.0};
    /// Stuck: less than `min_progress` (metres driven + radians turned) within this window.
    common::Seconds stuck_after{15.0};
    double min_progress = 0.05;
    /// Timed out: running longer than factor x expected duration, but at least min_timeout.
    double timeout_factor = 3.0;
    common::Seconds min_timeout{30.0};
};

/// The robot timer of thesis Figure 4.6: checks the navigation periodically and turns an
/// error into a failure description ("stuck ...", "battery empty", "timed out ...").
class NavigationTimer {
public:
    NavigationTimer(NavigationTimerConfig config, common::Timestamp start,
                    common::Seconds expected_duration);

    /// Check at `now` given the cumulative progress (metres + radians) since the start and
    /// the battery in percent. Looks only once per check period; returns the failure, if any.
    [[nodiscard]] std::optional<std::string> check(common::Timestamp now, double progress,
                                                   double battery_pct);

    [[nodiscard]] common::Seconds timeout() const { return timeout_; }

private:
    NavigationTimerConfig config_;
    common::Timestamp start_;
    common::Seconds expected_;
    common::Seconds timeout_;
    common::Timestamp next_check_;
    common::Timestamp progress_mark_time_;
    double progress_mark_ = 0.0;
};

}  // namespace roomwise::agent
