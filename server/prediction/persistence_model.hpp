#pragma once

#include <array>
#include <unordered_map>
#include <vector>

#include "prediction/forgetting.hpp"
#include "prediction/periodic_model.hpp"
#include "prediction/pooled_model.hpp"
#include "prediction/predictor.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::prediction {

/// A door's state lasts minutes: the latest measurement (state y0 at t0) dominates the next
/// minutes and fades into the long-term profile (the pooled model):
///
///     p(t) = rho y0 + (1 - rho) p_profile(t),   rho = exp(-(t - t0) / tau_{y0})
///
/// for t0 <= t <= t0 + max_gap (otherwise the profile alone). The profile is, per door, the
/// better on held-out data of the pooled and the periodic model: each measurement is first
/// predicted by both, and the lower forgotten Brier score wins (pooled until
/// profile_min_scored measurements). This is the two-state Markov
/// chain's relaxation towards its (time-varying) stationary probability, with one time
/// constant per state of the last measurement, i.e. learned open and closed dwell times.
/// tau_open and tau_closed are learned per door on held-out data: every pair of consecutive
/// measurements at most max_gap apart scores each tau of a fixed grid (0 = no persistence ...
/// 8 h) by the Brier score of predicting the second from the first; the grid value with the
/// lowest forgotten score wins (default_tau until min_pairs pairs).
class PersistenceModel final : public Predictor {
public:
    /// Precondition: validate(config).ok().
    explicit PersistenceModel(const PredictorConfig& config);

    [[nodiscard]] std::string_view name() const override { return "persistence"; }
    void observe(domain::DoorId door, domain::Timestamp at, bool open) override;
    void reset() override;
    [[nodiscard]] double p_open(domain::DoorId door, domain::Timestamp at) const override;
    [[nodiscard]] double uncertainty(domain::DoorId door, domain::Timestamp at) const override;
    /// The same samples and sum as Predictor::p_open_over, with the door's state looked up
    /// once per window instead of once per sample, and the pooled profile once per slot (it
    /// is constant within one).
    [[nodiscard]] double p_open_over(domain::DoorId door, domain::Timestamp window_begin,
                                     domain::Timestamp window_end) const override;

    /// The learned time constant (seconds) after a measurement that saw the door `open`.
    [[nodiscard]] double tau_s(domain::DoorId door, bool open) const;
    /// The long-term profile `door` uses now (the pooled or the periodic model).
    [[nodiscard]] const Predictor& profile(domain::DoorId door) const;
    [[nodiscard]] std::string describe(domain::DoorId door) const override;

    /// The tau grid, in seconds (0 first: no persistence).
    static const std::vector<double>& tau_grid_s();

private:
    struct DoorState {
        bool has_last = false;
        double last_s = 0.0;
        bool last_open = false;
        std::array<std::vector<double>, 2> score;  ///< per state of the earlier measurement
        std::array<long, 2> pairs{0, 0};
        std::array<double, 2> profile_score{0.0, 0.0};  ///< pooled, periodic
        long profile_scored = 0;
    };
    /// rho of the latest measurement of `door` at `t_s` (0 when it says nothing).
    [[nodiscard]] double rho(domain::DoorId door, double t_s) const;

    PersistenceModelConfig config_;
    PooledModel pooled_;
    PeriodicModel periodic_;
    Forgetting score_forgetting_;
    std::unordered_map<domain::DoorId, DoorState> doors_;
};

}  // namespace roomwise::prediction
