#include "robot_agent/navigation_timer.hpp"

#include <algorithm>

#include "absl/strings/str_format.h"
#include "domain/time.hpp"

namespace roomwise::agent {

NavigationTimer::NavigationTimer(NavigationTimerConfig config, domain::Timestamp start,
                                 domain::Seconds expected_duration)
    : config_(config),
      start_(start),
      expected_(expected_duration),
      timeout_(std::max(config.min_timeout, expected_duration * config.timeout_factor)),
      next_check_(domain::add(start, config.check_period)),
      progress_mark_time_(start) {}

std::optional<std::string> NavigationTimer::check(domain::Timestamp now, double progress,
                                                  double battery_pct) {
    if (now < next_check_) return std::nullopt;
    next_check_ = domain::add(now, config_.check_period);
    if (battery_pct <= 0.0) return std::string("battery empty");
    const domain::Seconds running = now - start_;
    if (running > timeout_) {
        return absl::StrFormat("timed out after %.0f s (expected %.0f s)", running.count(),
                               expected_.count());
    }
    if (progress - progress_mark_ >= config_.min_progress) {
        progress_mark_ = progress;
        progress_mark_time_ = now;
    } else if (domain::Seconds(now - progress_mark_time_) >= config_.stuck_after) {
        return absl::StrFormat("stuck: no progress for %.0f s",
                               domain::Seconds(now - progress_mark_time_).count());
    }
    return std::nullopt;
}

}  // namespace roomwise::agent
