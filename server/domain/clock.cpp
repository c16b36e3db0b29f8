#include "domain/clock.hpp"

namespace roomwise::domain {

Timestamp wall_now() { return std::chrono::system_clock::now(); }

std::chrono::steady_clock::time_point steady_now() { return std::chrono::steady_clock::now(); }

Timestamp SystemClock::now() const { return wall_now(); }

ScaledClock::ScaledClock(Timestamp epoch, double speed, Timestamp wall_anchor)
    : epoch_(epoch), speed_(speed), anchor_(wall_anchor) {}

ScaledClock::ScaledClock(Timestamp epoch, double speed) : ScaledClock(epoch, speed, wall_now()) {}

Timestamp ScaledClock::now() const { return at(wall_now()); }

Timestamp ScaledClock::at(Timestamp wall) const {
    const auto since = wall - anchor_;
    const auto scaled = std::chrono::duration_cast<Duration>(
        std::chrono::duration<double, Duration::period>(static_cast<double>(since.count()) * speed_));
    return epoch_ + scaled;
}

}  // namespace roomwise::domain
