#pragma once

#include <optional>
#include <string>

#include "domain/time.hpp"

namespace roomwise::agent {

struct NavigationTimerConfig {
    /// How often the timer looks at the navigation (simulated time).
    domain::Seconds check_period{1.0};
    /// Stuck: less than `min_progress` (metres driven + radians turned) within this window.
    domain::Seconds stuck_after{15.0};
    double min_progress = 0.05;
    /// Timed out: running longer than factor x expected duration, but at least min_timeout.
    double timeout_factor = 3.0;
    domain::Seconds min_timeout{30.0};
};

/// The robot timer of thesis Figure 4.6: checks the navigation periodically and turns an
/// error into a failure description ("stuck ...", "battery empty", "timed out ...").
class NavigationTimer {
public:
    NavigationTimer(NavigationTimerConfig config, domain::Timestamp start,
                    domain::Seconds expected_duration);

    /// Check at `now` given the cumulative progress (metres + radians) since the start and
    /// the battery in percent. Looks only once per check period; returns the failure, if any.
    [[nodiscard]] std::optional<std::string> check(domain::Timestamp now, double progress,
                                                   double battery_pct);

    [[nodiscard]] domain::Seconds timeout() const { return timeout_; }

private:
    NavigationTimerConfig config_;
    domain::Timestamp start_;
    domain::Seconds expected_;
    domain::Seconds timeout_;
    domain::Timestamp next_check_;
    domain::Timestamp progress_mark_time_;
    double progress_mark_ = 0.0;
};

}  // namespace roomwise::agent
