#include "domain/clock.hpp"

#include <algorithm>
#include <cassert>

namespace roomwise::domain {
namespace {

// A sleeper re-reads its clock at least this often, so a wall-clock step (NTP) or a
// speed of a paused simulation cannot strand it.
constexpr std::chrono::milliseconds kMaxWaitSlice{2000};

std::chrono::nanoseconds wall_wait(Seconds simulated_left, double speed) {
    const Seconds wall = simulated_left / speed;
    const auto ns = std::chrono::ceil<std::chrono::nanoseconds>(wall);
    return std::clamp(ns, std::chrono::nanoseconds{1}, std::chrono::nanoseconds{kMaxWaitSlice});
}

}  // namespace

Timestamp wall_now() { return std::chrono::system_clock::now(); }

SteadyTime steady_now() { return std::chrono::steady_clock::now(); }

// ---- SystemClock ----

Timestamp SystemClock::now() const { return wall_now(); }

bool SystemClock::sleep_until(Timestamp deadline, std::stop_token stop) const {
    std::mutex mu;
    std::condition_variable_any cv;
    std::unique_lock lock(mu);
    while (true) {
        const auto t = wall_now();
        if (t >= deadline) return true;
        if (stop.stop_requested()) return false;
        // Waits on the steady clock (wait_for), re-reading the wall clock after each slice.
        cv.wait_for(lock, stop, wall_wait(deadline - t, 1.0), [] { return false; });
    }
}

// ---- ScaledClock ----

ScaledClock::ScaledClock(Timestamp epoch, double speed, Timestamp wall_anchor)
    : epoch_(epoch), speed_(speed), anchor_(wall_anchor) {
    assert(speed > 0.0);
}

ScaledClock::ScaledClock(Timestamp epoch, double speed) : ScaledClock(epoch, speed, wall_now()) {}

ScaledClock::ScaledClock() : ScaledClock(wall_now(), 1.0) { anchor_ = epoch_; }

Timestamp ScaledClock::now() const { return at(wall_now()); }

double ScaledClock::speed() const {
    std::lock_guard lock(mu_);
    return speed_;
}

Timestamp ScaledClock::at(Timestamp wall) const {
    std::lock_guard lock(mu_);
    return at_locked(wall);
}

Timestamp ScaledClock::at_locked(Timestamp wall) const {
    const auto since = wall - anchor_;
    const auto scaled = std::chrono::duration_cast<Duration>(
        std::chrono::duration<double, Duration::period>(static_cast<double>(since.count()) * speed_));
    return epoch_ + scaled;
}

Timestamp ScaledClock::epoch() const {
    std::lock_guard lock(mu_);
    return epoch_;
}

Timestamp ScaledClock::wall_anchor() const {
    std::lock_guard lock(mu_);
    return anchor_;
}

void ScaledClock::reset(Timestamp epoch, double speed, Timestamp wall_anchor) {
    assert(speed > 0.0);
    {
        std::lock_guard lock(mu_);
        epoch_ = epoch;
        speed_ = speed;
        anchor_ = wall_anchor;
        ++generation_;
    }
    changed_.notify_all();
}

bool ScaledClock::sleep_until(Timestamp deadline, std::stop_token stop) const {
    std::unique_lock lock(mu_);
    while (true) {
        const auto t = at_locked(wall_now());
        if (t >= deadline) return true;
        if (stop.stop_requested()) return false;
        // The wall time left at this speed; a reset() wakes the wait, which then recomputes it.
        const auto generation = generation_;
        changed_.wait_for(lock, stop, wall_wait(deadline - t, speed_),
                          [&] { return generation_ != generation; });
    }
}

// ---- ManualClock ----

Timestamp ManualClock::now() const {
    std::lock_guard lock(mu_);
    return now_;
}

void ManualClock::advance_by(Duration d) {
    {
        std::lock_guard lock(mu_);
        now_ += d;
    }
    moved_.notify_all();
}

void ManualClock::set(Timestamp t) {
    {
        std::lock_guard lock(mu_);
        now_ = t;
    }
    moved_.notify_all();
}

int ManualClock::sleepers() const {
    std::lock_guard lock(mu_);
    return sleepers_;
}

bool ManualClock::sleep_until(Timestamp deadline, std::stop_token stop) const {
    std::unique_lock lock(mu_);
    ++sleepers_;
    // Only advance()/set() move the time, and they notify; the stop token's callback notifies too.
    const bool reached = moved_.wait(lock, stop, [&] { return now_ >= deadline; });
    --sleepers_;
    return reached;
}

}  // namespace roomwise::domain
