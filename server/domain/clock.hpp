#pragma once

#include <atomic>
#include <chrono>
#include <mutex>

#include "domain/time.hpp"

namespace roomwise::domain {

/// The only way the server reads time (shape of Abseil's Clock). The core takes `now` as an
/// argument instead; services hold a Clock.
class Clock {
public:
    virtual ~Clock() = default;
    /// Current (possibly simulated) time.
    [[nodiscard]] virtual Timestamp now() const = 0;
    /// How many simulated seconds pass per wall second (1 for real time).
    [[nodiscard]] virtual double speed() const = 0;
};

/// Wall-clock time, the default for real robots.
class SystemClock final : public Clock {
public:
    [[nodiscard]] Timestamp now() const override;
    [[nodiscard]] double speed() const override { return 1.0; }
};

/// Simulated time: `epoch` at the moment of construction, then `speed` simulated seconds per
/// wall second. Every process of a simulation derives the same time from (epoch, anchor, speed).
class ScaledClock final : public Clock {
public:
    ScaledClock(Timestamp epoch, double speed, Timestamp wall_anchor);
    ScaledClock(Timestamp epoch, double speed);
    [[nodiscard]] Timestamp now() const override;
    /// The simulated time at wall time `wall`.
    [[nodiscard]] Timestamp at(Timestamp wall) const;
    [[nodiscard]] double speed() const override { return speed_; }
    [[nodiscard]] Timestamp epoch() const { return epoch_; }
    [[nodiscard]] Timestamp wall_anchor() const { return anchor_; }

private:
    Timestamp epoch_;
    double speed_;
    Timestamp anchor_;
};

/// A clock that only moves when told to, for tests.
class ManualClock final : public Clock {
public:
    explicit ManualClock(Timestamp start) : now_(start) {}
    [[nodiscard]] Timestamp now() const override {
        std::lock_guard lock(mu_);
        return now_;
    }
    [[nodiscard]] double speed() const override { return 1.0; }
    void advance(Duration d) {
        std::lock_guard lock(mu_);
        now_ += d;
    }
    void set(Timestamp t) {
        std::lock_guard lock(mu_);
        now_ = t;
    }

private:
    mutable std::mutex mu_;
    Timestamp now_;
};

/// Wall time read for anchoring; the one other place allowed to call ::now().
[[nodiscard]] Timestamp wall_now();

/// Monotonic time for measuring durations (latencies, timeouts); never stored.
[[nodiscard]] std::chrono::steady_clock::time_point steady_now();

}  // namespace roomwise::domain
