#pragma once

#include <chrono>
#include <cmath>

#include "domain/time.hpp"

namespace roomwise::prediction {

/// Seconds since the Unix epoch as a double (the models' internal time axis).
[[nodiscard]] inline double unix_seconds(domain::Timestamp t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}

/// Exponential forgetting with a half-life, in a form where the order of additions does not
/// matter: a measurement taken at t is added with weight 2^((t - origin) / half_life) and a
/// sum is read at time `now` multiplied by scale(now) = 2^(-(now - origin) / half_life), so a
/// measurement half a half-life older than `now` counts 1/sqrt(2). A half-life of 0 means
/// never forget (every weight 1). When weights would overflow, the owner rescales its sums
/// (rebase) and the origin moves.
class Forgetting {
public:
    /// `half_life` >= 0; 0 = never forget.
    explicit Forgetting(std::chrono::seconds half_life)
        : half_life_s_(static_cast<double>(half_life.count())) {}

    /// Weight of a measurement taken at `t_s` (unix seconds). If the weight would exceed
    /// 2^kMaxExponent, calls rescale(factor) first, which must multiply every stored sum by
    /// `factor`, and moves the origin.
    template <typename Rescale>
    double weight(double t_s, Rescale&& rescale) {
        if (half_life_s_ <= 0.0) return 1.0;
        if (!has_origin_) {
            origin_s_ = t_s;
            has_origin_ = true;
        }
        double e = (t_s - origin_s_) / half_life_s_;
        if (e > kMaxExponent) {
            const double shift = std::floor(e);
            rescale(std::exp2(-shift));
            origin_s_ += shift * half_life_s_;
            e -= shift;
        }
        return std::exp2(e);
    }

    /// Multiplier that turns stored sums into weights relative to `now_s`.
    [[nodiscard]] double scale(double now_s) const {
        if (half_life_s_ <= 0.0 || !has_origin_) return 1.0;
        return std::exp2(-(now_s - origin_s_) / half_life_s_);
    }

    void reset() { has_origin_ = false; }

private:
    static constexpr double kMaxExponent = 400.0;
    double half_life_s_;
    double origin_s_ = 0.0;
    bool has_origin_ = false;
};

}  // namespace roomwise::prediction
