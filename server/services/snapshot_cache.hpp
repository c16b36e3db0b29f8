#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <optional>

#include "domain/fleet_state.hpp"

namespace roomwise::services {

/// Shares allocation snapshots among task requests, so that a fleet of robots asking at the
/// same time does not load the same four tables once per request (docs/benchmarks.md, fleet).
///
/// A request may use a snapshot when
/// - its load started after every change this server reported before the request arrived
///   (`version()`, TaskRepository::changes(): submissions, claims, results, cancels, lease
///   releases), so a robot never misses a task submitted before it asked; and
/// - its load started at most `max_age` before the request arrived, which bounds how stale the
///   parts this server does not count can be: learned door possibilities, charging-station
///   states reported by the stations, and other servers' writes (whose claims are settled by
///   the database's row locks anyway).
/// Otherwise the request loads one itself, and requests arriving meanwhile that may use that
/// load wait for it instead of loading their own. A load that throws (database away) throws in
/// every request waiting for it. Time is injected, so all of this is tested without a database.
class SnapshotCache {
public:
    using Time = std::chrono::steady_clock::time_point;
    using Snapshot = std::shared_ptr<const domain::AllocationSnapshot>;

    struct Loaded {
        Snapshot snapshot;
        Time started;  ///< when its load started (at most that old)
    };

    struct Sources {
        std::function<domain::AllocationSnapshot()> load;
        std::function<std::uint64_t()> version;
        std::function<Time()> now;
    };

    SnapshotCache(Sources sources, std::chrono::milliseconds max_age);

    /// A snapshot this request may use (above); `not_before`: its load must also have started
    /// at or after that time (after a lost claim race, to see the winner's commit).
    Loaded get(std::optional<Time> not_before = std::nullopt);

    /// Loads done and requests answered from a shared load, for tests and /metrics.
    [[nodiscard]] std::uint64_t loads() const;
    [[nodiscard]] std::uint64_t shared() const;

private:
    struct Load {
        std::uint64_t version;  ///< version() when it started
        Time started;
        std::shared_future<Loaded> result;
    };
    [[nodiscard]] bool usable(std::uint64_t version, Time started, std::uint64_t want,
                              Time asked, std::optional<Time> not_before) const;

    Sources sources_;
    std::chrono::milliseconds max_age_;
    mutable std::mutex mu_;
    std::optional<Load> latest_;  ///< the newest finished load
    std::list<Load> in_flight_;
    std::uint64_t loads_ = 0;
    std::uint64_t shared_ = 0;
};

}  // namespace roomwise::services
