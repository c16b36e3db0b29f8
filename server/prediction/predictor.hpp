#pragma once

#include <algorithm>
#include <chrono>
#include <span>
#include <string>
#include <string_view>

#include "domain/building.hpp"
#include "domain/measurement.hpp"
#include "domain/time.hpp"

namespace roomwise::prediction {

/// Predicts whether a door is open at a given time from the measurements seen so far.
///
/// The stored measurements are the source of truth; a Predictor's state is a cache of them.
/// `rebuild(all measurements)` and feeding the same measurements one by one to `observe` in
/// time order give the same predictions (tests/unit/prediction checks this on random
/// sequences). Measurements of one door are expected in time order; rebuild sorts them.
///
/// Not synchronised: a server shares one behind its own lock (see the allocator's adapter).
/// Queries never change the state, and the state never depends on the query time.
class Predictor {
public:
    virtual ~Predictor() = default;

    /// The model's name, as the factory knows it (`slot`, `pooled`, ...).
    [[nodiscard]] virtual std::string_view name() const = 0;

    /// Adds one measurement: `door` was seen `open` (or closed) at `at`.
    virtual void observe(domain::DoorId door, domain::Timestamp at, bool open) = 0;

    /// Forgets every measurement (a model that knows nothing).
    virtual void reset() = 0;

    /// Probability (0..1) that `door` is open at `at`. A door never observed gets the model's
    /// prior (0.5 unless configured).
    [[nodiscard]] virtual double p_open(domain::DoorId door, domain::Timestamp at) const = 0;

    /// Uncertainty of p_open as an approximate standard deviation of the estimated probability
    /// (0..0.5): 0.29 (uniform) for a door never seen, shrinking like 1/sqrt(n) with the
    /// evidence behind the estimate. For gather decisions: measure where it is high.
    [[nodiscard]] virtual double uncertainty(domain::DoorId door, domain::Timestamp at) const = 0;

    /// Probability that `door` is open at the moment of arrival when the arrival is uniformly
    /// distributed over [window_begin, window_end]: the mean of p_open over the window, sampled
    /// every minute (and at both ends). An empty or reversed window is the instant window_begin.
    [[nodiscard]] virtual double p_open_over(domain::DoorId door, domain::Timestamp window_begin,
                                             domain::Timestamp window_end) const;

    /// What the model uses for `door` right now, in a few words (for reports and logs), e.g.
    /// "order 2" or "tau open 30 min"; empty when there is nothing to say.
    [[nodiscard]] virtual std::string describe(domain::DoorId door) const;

    /// Replaces the state by one built from `measurements` (any order; sorted by measured_at,
    /// then id, before they are observed).
    virtual void rebuild(std::span<const domain::Measurement> measurements);

protected:
    /// p_open_over's rule with `p(t)` for p_open: the trapezoid rule over one-minute steps of
    /// [window_begin, window_end]. A model that answers many times of one door faster than
    /// one p_open each overrides p_open_over with this and its own `p` (the same samples, in
    /// the same order, so the same sum to the last bit).
    template <class P>
    [[nodiscard]] static double trapezoid(domain::Timestamp window_begin,
                                          domain::Timestamp window_end, P&& p);
};

template <class P>
double Predictor::trapezoid(domain::Timestamp window_begin, domain::Timestamp window_end, P&& p) {
    if (window_end <= window_begin) return p(window_begin);
    // Door states last minutes, so a finer step changes nothing and a long window stays cheap
    // (a 2 h window is 121 queries).
    constexpr auto kStep = std::chrono::minutes(1);
    const auto span = window_end - window_begin;
    const auto steps = std::max<long>(1, static_cast<long>(span / kStep));
    const auto step = span / steps;
    const double first = p(window_begin);
    const double last = p(window_end);
    double sum = 0.5 * (first + last);
    for (long i = 1; i < steps; ++i) sum += p(window_begin + step * i);
    return sum / static_cast<double>(steps);
}

}  // namespace roomwise::prediction
