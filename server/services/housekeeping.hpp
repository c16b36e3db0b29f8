#pragma once

#include <atomic>

#include "domain/clock.hpp"
#include "services/fleet_events.hpp"
#include "services/ports/environment_store.hpp"
#include "services/ports/task_store.hpp"

namespace roomwise::services {

/// The server's background round, run about once a second: tasks whose lease ended go back to
/// the queue (or free their door/station), the robots' noted heartbeats are written, and robots
/// silent too long are marked disconnected. Whether the store answered is the server's
/// readiness.
class Housekeeping {
public:
    struct Options {
        /// Streams renew a robot's `last_seen` at least every few wall seconds; a robot silent
        /// for this much wall time has no stream (its server may have crashed).
        double stale_after_wall_s = 30.0;
    };

    Housekeeping(TaskStore& tasks, FleetEvents& events, EnvironmentStore& robots,
                 const domain::Clock& clock, Options options);

    /// One round; each step runs only when the ones before it reached the store. Returns (and
    /// keeps, for `ready`) whether all did. Never throws: a store that throws is not ready.
    bool run_once();

    /// Whether the last round reached the store (false before the first).
    [[nodiscard]] bool ready() const { return ready_.load(); }

    /// The time before which a robot last seen counts as gone, at simulated time `now`.
    [[nodiscard]] domain::Timestamp stale_before(domain::Timestamp now) const;

private:
    TaskStore& tasks_;
    FleetEvents& events_;
    EnvironmentStore& robots_;
    const domain::Clock& clock_;
    Options options_;
    std::atomic<bool> ready_{false};
};

}  // namespace roomwise::services
