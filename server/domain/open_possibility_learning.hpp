#pragma once

namespace roomwise::domain {

/// The learned open possibility of one door slot: the mean of a Beta prior with pseudo-count `k`
/// centred on `init` (0..1), updated with `opened` of `total` measurements:
/// (k * init + opened) / (k + total). With no measurements it is `init`; as `total` grows it
/// approaches the observed ratio. Preconditions: 0 <= opened <= total, k >= 0, k + total > 0.
[[nodiscard]] inline double learned_possibility(double init, long opened, long total, double k) {
    return (k * init + static_cast<double>(opened)) / (k + static_cast<double>(total));
}

}  // namespace roomwise::domain
