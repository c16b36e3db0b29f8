#include "services/housekeeping.hpp"

#include <spdlog/spdlog.h>

namespace roomwise::services {

Housekeeping::Housekeeping(TaskStore& tasks, FleetEvents& events, EnvironmentStore& robots,
                           const domain::Clock& clock, Options options)
    : tasks_(tasks), events_(events), robots_(robots), clock_(clock), options_(options) {}

domain::Timestamp Housekeeping::stale_before(domain::Timestamp now) const {
    // Wall seconds of silence are this many simulated seconds at the clock's speed.
    return now - std::chrono::duration_cast<domain::Duration>(
                     clock_.simulated_of_wall(domain::Seconds(options_.stale_after_wall_s)));
}

bool Housekeeping::run_once() {
    bool ok = false;
    try {
        auto n = tasks_.requeue_expired_leases(clock_.now());
        ok = n.ok();
        if (n.ok() && *n > 0) spdlog::info("{} task(s) whose lease expired were released", *n);
    } catch (...) {
        ok = false;
    }
    try {
        if (ok) (void)events_.flush_heartbeats();
    } catch (...) {
        ok = false;
    }
    try {
        if (ok) (void)robots_.mark_stale_robots_disconnected(stale_before(clock_.now()));
    } catch (...) {
        ok = false;
    }
    if (ok != ready_.exchange(ok)) {
        spdlog::info("readiness: {}", ok ? "serving" : "database unreachable");
    }
    return ok;
}

}  // namespace roomwise::services
