#pragma once

#include <chrono>
#include <mutex>

#include "common/time.hpp"

namespace roomwise::common {

/// The only way agent and simulator read (simulated) time, shape of Abseil's Clock.
class Clock {
public:
    virtual ~Clock() = default;
    /// Current (possibly simulated) time.
    [[nodiscard]] virtual Timestamp now() const = 0;
    /// Simulated seconds per wall second.
    [[nodiscard]] virtual double speed() const = 0;
};

/// The simulation clock of ClockInfo (robot_link.proto): now = epoch + speed * (wall - anchor).
/// Every process of a simulation derives the same time from the same three values.
class ScaledClock final : public Clock {
public:
    ScaledClock(Timestamp epoch, Timestamp wall_anchor, double speed);
    [[nodiscard]] Timestamp now() const override;
    [[nodiscard]] double speed() const override;
    /// Replace the parameters (the server re-anchored or changed speed).
    void reset(Timestamp epoch, Timestamp wall_anchor, double speed);
    /// The simulated time at the wall anchor.
    [[nodiscard]] Timestamp epoch() const;

private:
    mutable std::mutex mu_;
    Timestamp epoch_;
    Timestamp anchor_;
    double speed_;
};

/// A clock that moves only when told to, for tests.
class ManualClock final : public Clock {
public:
    explicit ManualClock(Timestamp start) : now_(start) {}
    [[nodiscard]] Timestamp now() const override {
        std::lock_guard lock(mu_);
        return now_;
    }
    [[nodiscard]] double speed() const override { return 1.0; }
    void advance(Seconds d) {
        std::lock_guard lock(mu_);
        now_ = add(now_, d);
    }

private:
    mutable std::mutex mu_;
    Timestamp now_;
};

/// Wall time (system_clock), for anchoring and ids; one of the two places allowed to read it.
[[nodiscard]] Timestamp wall_now();
/// Monotonic wall time for loop pacing and timeouts.
[[nodiscard]] std::chrono::steady_clock::time_point steady_now();

}  // namespace roomwise::common
