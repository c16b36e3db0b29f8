#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>

namespace roomwise::domain {

/// How the open-possibility table learns: its slots (domain::week_slot_of) and the strength of
/// its prior. One value, made once from the server's settings (app::possibility_learning), for
/// every store and table that learns, so they count and weigh alike.
struct PossibilityLearning {
    std::chrono::minutes slot_length{60};  ///< divides 24 h
    double pseudo_count = 4.0;             ///< k of learned_possibility, >= 0
};

/// The learned open possibility of one door slot: the mean of a Beta prior with pseudo-count `k`
/// centred on `init` (0..1), updated with `opened` of `total` measurements:
/// (k * init + opened) / (k + total). With no measurements it is `init`; as `total` grows it
/// approaches the observed ratio. Preconditions: 0 <= opened <= total, k >= 0, k + total > 0.
[[nodiscard]] inline double learned_possibility(double init, long opened, long total, double k) {
    return (k * init + static_cast<double>(opened)) / (k + static_cast<double>(total));
}

/// The standard deviation of that Beta posterior, Beta(k init + opened, k (1 - init) + total -
/// opened): sqrt(p (1 - p) / (k + total + 1)) with p = learned_possibility(...). How uncertain
/// the slot's possibility is: 0.22 for an unmeasured slot with k = 4 and init 0.5, shrinking
/// like 1/sqrt(total). Same preconditions.
[[nodiscard]] inline double learned_possibility_sd(double init, long opened, long total, double k) {
    const double p = learned_possibility(init, opened, total, k);
    return std::sqrt(std::max(0.0, p * (1.0 - p)) / (k + static_cast<double>(total) + 1.0));
}

}  // namespace roomwise::domain
