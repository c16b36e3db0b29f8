#pragma once

#include <complex>
#include <unordered_map>
#include <vector>

#include "prediction/forgetting.hpp"
#include "prediction/predictor.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::prediction {

/// FreMEn (Krajnik et al., T-RO 2017): a door's state as a mean plus its strongest periodic
/// components among the periods T_k = 1 week / k, k = 1..max_components:
///
///     gamma_k = (1/n) sum_i (s_i - mu) e^{-j 2 pi t_i / T_k}
///     p(t)    = clamp(mu + sum_{k in top m} 2 |gamma_k| cos(2 pi t / T_k + arg gamma_k), 0, 1)
///
/// with the sums kept incrementally (sum s e^{-jwt} and sum e^{-jwt}, so gamma is exact for any
/// sampling). The order m is chosen per door on held-out data: every measurement is first
/// predicted by each order 0..max_order, then added; the order with the lowest forgotten Brier
/// score of those predictions wins (default_order until min_scored measurements).
class PeriodicModel final : public Predictor {
public:
    /// Precondition: validate(config).ok().
    explicit PeriodicModel(const PredictorConfig& config);

    [[nodiscard]] std::string_view name() const override { return "periodic"; }
    void observe(domain::DoorId door, domain::Timestamp at, bool open) override;
    void reset() override;
    [[nodiscard]] double p_open(domain::DoorId door, domain::Timestamp at) const override;
    [[nodiscard]] double uncertainty(domain::DoorId door, domain::Timestamp at) const override;

    /// The order the door currently uses (default_order for an unknown door).
    [[nodiscard]] int order_of(domain::DoorId door) const;
    [[nodiscard]] std::string describe(domain::DoorId door) const override;

private:
    /// One periodic component of a door, as the prediction uses it.
    struct Component {
        double amplitude;  ///< |gamma_k|
        int k;             ///< the period is 1 week / k
        double arg;        ///< arg gamma_k
    };
    struct DoorState {
        double n = 0.0;
        double sum = 0.0;
        std::vector<std::complex<double>> s_rot;  ///< sum s_i e^{-j w_k t_i}, per k
        std::vector<std::complex<double>> rot;    ///< sum e^{-j w_k t_i}, per k
        std::vector<double> score;                ///< forgotten Brier sum per order
        double score_weight = 0.0;
        long scored = 0;
        /// The components strongest first, recomputed after each measurement (so a prediction
        /// neither sorts nor takes arguments; readers share the model under a lock and must not
        /// write).
        std::vector<Component> ranked;
    };
    /// Recomputes d.ranked from d's sums.
    static void rank(DoorState& d);
    /// p(t) for orders 0..max_order of `d` (out[m] for m > top stays the prior).
    void predict_all(const DoorState& d, double t_s, std::vector<double>& out) const {
        predict_up_to(d, t_s, config_.max_order, out);
    }
    /// p(t) for orders 0..top of `d` into out[0..top].
    void predict_up_to(const DoorState& d, double t_s, int top, std::vector<double>& out) const;
    [[nodiscard]] int best_order(const DoorState& d) const;

    PeriodicModelConfig config_;
    double prior_;
    Forgetting score_forgetting_;
    std::unordered_map<domain::DoorId, DoorState> doors_;
};

}  // namespace roomwise::prediction
