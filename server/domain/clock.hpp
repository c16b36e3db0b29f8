#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <stop_token>

#include "domain/time.hpp"

namespace roomwise::domain {

/// The only way any Roomwise process reads (possibly simulated) time, and the only way its loops
/// wait for it (shape of Abseil's Clock: TimeNow, SleepUntil). The pure core takes `now` as an
/// argument instead; services and loops hold a Clock. One interface for the server, the robot
/// agent, the simulator and the VDA 5050 bridge.
class Clock {
public:
    virtual ~Clock() = default;
    /// Current (possibly simulated) time.
    [[nodiscard]] virtual Timestamp now() const = 0;
    /// How many simulated seconds pass per wall second (1 for real time).
    [[nodiscard]] virtual double speed() const = 0;
    /// Blocks until now() >= `deadline` (in this clock's time) or until `stop` is requested,
    /// whichever comes first. True when the deadline was reached, false when stopped first
    /// (including a stop requested before the call). A deadline already passed returns true at
    /// once.
    virtual bool sleep_until(Timestamp deadline, std::stop_token stop) const = 0;

    /// sleep_until without interruption.
    void sleep_until(Timestamp deadline) const { (void)sleep_until(deadline, std::stop_token{}); }
    /// Sleeps `d` of this clock's time (simulated time for a scaled clock).
    bool sleep_for(Duration d, std::stop_token stop) const { return sleep_until(now() + d, stop); }

    /// The simulated length of `wall` seconds of wall time at the current speed. For policies
    /// configured in wall seconds (stale robots, the idle-retry floor, the shortest lease):
    /// the one place that turns wall into simulated time.
    [[nodiscard]] Seconds simulated_of_wall(Seconds wall) const { return wall * speed(); }
};

/// Wall-clock time, the default for real robots.
class SystemClock final : public Clock {
public:
    [[nodiscard]] Timestamp now() const override;
    [[nodiscard]] double speed() const override { return 1.0; }
    using Clock::sleep_until;
    bool sleep_until(Timestamp deadline, std::stop_token stop) const override;
};

/// Simulated time: now = epoch + speed * (wall - wall_anchor), the ClockInfo of
/// robot_link.proto. Every process of a simulation derives the same time from the same three
/// values. Thread-safe; reset() re-anchors (a server restart, a new speed) and wakes every
/// sleeper, which then waits for its deadline on the new time line.
class ScaledClock final : public Clock {
public:
    /// Precondition: speed > 0.
    ScaledClock(Timestamp epoch, double speed, Timestamp wall_anchor);
    /// Anchored at the wall time of construction.
    ScaledClock(Timestamp epoch, double speed);
    /// Real time (speed 1, epoch = anchor = now) until reset().
    ScaledClock();

    [[nodiscard]] Timestamp now() const override;
    [[nodiscard]] double speed() const override;
    using Clock::sleep_until;
    bool sleep_until(Timestamp deadline, std::stop_token stop) const override;

    /// Replace the parameters (same order as the constructor). Precondition: speed > 0.
    void reset(Timestamp epoch, double speed, Timestamp wall_anchor);
    /// The simulated time at wall time `wall`.
    [[nodiscard]] Timestamp at(Timestamp wall) const;
    /// The simulated time at the wall anchor.
    [[nodiscard]] Timestamp epoch() const;
    [[nodiscard]] Timestamp wall_anchor() const;

private:
    [[nodiscard]] Timestamp at_locked(Timestamp wall) const;

    mutable std::mutex mu_;
    mutable std::condition_variable_any changed_;
    Timestamp epoch_;
    double speed_;
    Timestamp anchor_;
    std::uint64_t generation_ = 0;  ///< bumped by reset(): sleepers recompute their wall deadline
};

/// A clock that only moves when told to, for tests and the what-if simulation (Abseil's
/// SimulatedClock): advance() and set() wake every sleeper whose deadline is reached; nobody
/// wakes before. Thread-safe.
class ManualClock final : public Clock {
public:
    explicit ManualClock(Timestamp start, double speed = 1.0) : now_(start), speed_(speed) {}

    [[nodiscard]] Timestamp now() const override;
    /// The speed it reports (it never moves by itself): for services whose wall-second
    /// policies scale with the speed.
    [[nodiscard]] double speed() const override { return speed_; }
    using Clock::sleep_until;
    bool sleep_until(Timestamp deadline, std::stop_token stop) const override;

    template <class Rep, class Period>
    void advance(std::chrono::duration<Rep, Period> d) {
        advance_by(std::chrono::duration_cast<Duration>(d));
    }
    /// Moves to `t` (also backwards: sleepers keep waiting for their deadline).
    void set(Timestamp t);
    /// How many threads are in sleep_until now, so a test can advance once they wait.
    [[nodiscard]] int sleepers() const;

private:
    void advance_by(Duration d);

    mutable std::mutex mu_;
    mutable std::condition_variable_any moved_;
    Timestamp now_;
    double speed_;
    mutable int sleepers_ = 0;
};

/// Wall time read for anchoring and ids; with steady_now() the only reads of ::now() outside
/// the clocks.
[[nodiscard]] Timestamp wall_now();

/// Monotonic wall time for measuring durations (latencies, timeouts); never stored.
using SteadyTime = std::chrono::steady_clock::time_point;
[[nodiscard]] SteadyTime steady_now();
/// An injected source of steady time (the Dispatcher's reservation hold, latency figures);
/// tests pass a manual one.
using SteadyClock = std::function<SteadyTime()>;

}  // namespace roomwise::domain
