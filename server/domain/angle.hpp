#pragma once

#include <cmath>
#include <numbers>

namespace roomwise::domain {

/// `a` wrapped to (-pi, pi], radians (headings and turns of the agent's motion and battery model).
[[nodiscard]] inline double normalize_angle_rad(double a) {
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace roomwise::domain
