#pragma once

#include <unordered_map>
#include <vector>

#include "prediction/predictor.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::prediction {

/// The thesis's open-possibility table (table 3.4) as a Predictor, kept as the baseline: one
/// cell per door x ISO weekday x time-of-day slot (UTC), p = (k * prior + opened) / (k + total)
/// (domain::learned_possibility). Nothing is shared between cells and nothing is forgotten.
class SlotModel final : public Predictor {
public:
    /// Precondition: validate(config).ok().
    explicit SlotModel(const PredictorConfig& config);

    [[nodiscard]] std::string_view name() const override { return "slot"; }
    void observe(domain::DoorId door, domain::Timestamp at, bool open) override;
    void reset() override { cells_.clear(); }
    [[nodiscard]] double p_open(domain::DoorId door, domain::Timestamp at) const override;
    [[nodiscard]] double uncertainty(domain::DoorId door, domain::Timestamp at) const override;

private:
    struct Cell {
        long opened = 0;
        long total = 0;
    };
    [[nodiscard]] std::size_t cell_of(domain::Timestamp at) const;
    [[nodiscard]] const Cell* find(domain::DoorId door, domain::Timestamp at) const;

    SlotModelConfig config_;
    double prior_;
    int slots_per_day_;
    std::unordered_map<domain::DoorId, std::vector<Cell>> cells_;
};

}  // namespace roomwise::prediction
