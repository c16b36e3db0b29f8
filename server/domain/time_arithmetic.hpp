#pragma once

#include <chrono>

#include "domain/time.hpp"

namespace roomwise::domain {

/// `t + d` for a fractional-second duration (simulated sub-steps, dwell times, retry delays).
[[nodiscard]] inline Timestamp add(Timestamp t, Seconds d) {
    return t + std::chrono::duration_cast<Duration>(d);
}

}  // namespace roomwise::domain
