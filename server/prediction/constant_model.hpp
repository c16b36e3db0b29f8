#pragma once

#include <unordered_map>

#include "prediction/predictor.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::prediction {

/// One number per door, the mean of all its measurements (Beta prior around prior_open):
/// the floor every other model has to beat. Used by the evaluation as the baseline.
class ConstantModel final : public Predictor {
public:
    explicit ConstantModel(const PredictorConfig& config);

    [[nodiscard]] std::string_view name() const override { return "constant"; }
    void observe(domain::DoorId door, domain::Timestamp at, bool open) override;
    void reset() override { counts_.clear(); }
    [[nodiscard]] double p_open(domain::DoorId door, domain::Timestamp at) const override;
    [[nodiscard]] double uncertainty(domain::DoorId door, domain::Timestamp at) const override;

private:
    struct Counts {
        long opened = 0;
        long total = 0;
    };
    double prior_;
    double k_;
    std::unordered_map<domain::DoorId, Counts> counts_;
};

}  // namespace roomwise::prediction
