#pragma once

#include <memory>
#include <unordered_map>
#include <vector>

#include "prediction/forgetting.hpp"
#include "prediction/predictor.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::prediction {

/// The default: per door, the candidate (persistence, pooled, periodic, slot) with the best
/// recent held-out score answers. Every measurement is first predicted by each candidate, then
/// given to all of them; a candidate's score is its Brier score over those predictions,
/// forgotten with automatic.score_half_life. Until a door has automatic.min_scored scored
/// measurements, persistence answers. Ties go to the earlier candidate in that list.
class AutoModel final : public Predictor {
public:
    /// Precondition: validate(config).ok().
    explicit AutoModel(const PredictorConfig& config);

    [[nodiscard]] std::string_view name() const override { return "auto"; }
    void observe(domain::DoorId door, domain::Timestamp at, bool open) override;
    void reset() override;
    [[nodiscard]] double p_open(domain::DoorId door, domain::Timestamp at) const override;
    [[nodiscard]] double uncertainty(domain::DoorId door, domain::Timestamp at) const override;
    /// The chosen candidate's p_open_over (it answers every sample of the window).
    [[nodiscard]] double p_open_over(domain::DoorId door, domain::Timestamp window_begin,
                                     domain::Timestamp window_end) const override;

    /// The candidate that answers for `door` now.
    [[nodiscard]] const Predictor& chosen(domain::DoorId door) const;
    [[nodiscard]] std::string describe(domain::DoorId door) const override;

private:
    struct DoorScore {
        std::vector<double> brier;  ///< forgotten sum per candidate
        long scored = 0;
    };
    AutoModelConfig config_;
    std::vector<std::unique_ptr<Predictor>> candidates_;
    Forgetting forgetting_;
    std::unordered_map<domain::DoorId, DoorScore> scores_;
};

}  // namespace roomwise::prediction
