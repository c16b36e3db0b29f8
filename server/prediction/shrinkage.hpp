#pragma once

#include <algorithm>
#include <cmath>

namespace roomwise::prediction {

/// The mean of a Beta prior of weight `k` pseudo-measurements centred on `prior` (0..1),
/// updated with `opened` of `total` (possibly fractional, forgotten) measurements:
/// (k * prior + opened) / (k + total); `prior` when k + total is 0.
[[nodiscard]] inline double shrink(double prior, double k, double opened, double total) {
    const double den = k + total;
    if (!(den > 0.0)) return prior;
    return std::clamp((k * prior + opened) / den, 0.0, 1.0);
}

/// Approximate standard deviation of a probability `p` estimated from `n_eff` measurements
/// (pseudo-counts included): sqrt(p (1 - p) / (n_eff + 1)), the Beta posterior's for large n.
[[nodiscard]] inline double estimate_sd(double p, double n_eff) {
    return std::sqrt(std::max(0.0, p * (1.0 - p)) / (std::max(0.0, n_eff) + 1.0));
}

}  // namespace roomwise::prediction
