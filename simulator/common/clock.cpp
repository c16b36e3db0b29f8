#include "common/clock.hpp"

namespace roomwise::common {

Timestamp wall_now() { return std::chrono::system_clock::now(); }

std::chrono::steady_clock::time_point steady_now() { return std::chrono::steady_clock::now(); }

ScaledClock::ScaledClock(Timestamp epoch, Timestamp wall_anchor, double speed)
    : epoch_(epoch), anchor_(wall_anchor), speed_(speed) {}

Timestamp ScaledClock::now() const {
    std::lock_guard lock(mu_);
    const Seconds wall = wall_now() - anchor_;
    return add(epoch_, wall * speed_);
}

double ScaledClock::speed() const {
    std::lock_guard lock(mu_);
    return speed_;
}

void ScaledClock::reset(Timestamp epoch, Timestamp wall_anchor, double speed) {
    std::lock_guard lock(mu_);
    epoch_ = epoch;
    anchor_ = wall_anchor;
    speed_ = speed;
}

Timestamp ScaledClock::epoch() const {
    std::lock_guard lock(mu_);
    return epoch_;
}

}  // namespace roomwise::common
