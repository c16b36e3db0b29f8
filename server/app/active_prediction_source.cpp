#include "app/active_prediction_source.hpp"

namespace roomwise::app {
namespace {

class TableSource final : public services::DoorPredictionSource {
public:
    TableSource(const allocator::OpenPossibilityTable& table, bool oracle)
        : table_(table), oracle_(oracle) {}
    std::string model() const override { return oracle_ ? "oracle" : "table"; }
    const domain::OpenPossibilityLookup& lookup() const override { return table_; }
    double uncertainty(domain::DoorId door, domain::Timestamp at) const override {
        return table_.uncertainty(door, at);
    }

private:
    const allocator::OpenPossibilityTable& table_;
    bool oracle_;
};

class PredictorSource final : public services::DoorPredictionSource {
public:
    explicit PredictorSource(const prediction::SharedPredictor& predictor) : predictor_(predictor) {}
    std::string model() const override { return predictor_.name(); }
    const domain::OpenPossibilityLookup& lookup() const override { return predictor_; }
    double uncertainty(domain::DoorId door, domain::Timestamp at) const override {
        return predictor_.uncertainty(door, at);
    }
    std::string describe(domain::DoorId door) const override { return predictor_.describe(door); }

private:
    const prediction::SharedPredictor& predictor_;
};

}  // namespace

std::unique_ptr<services::DoorPredictionSource> make_active_prediction_source(
    const prediction::SharedPredictor* predictor, const allocator::OpenPossibilityTable& table,
    bool oracle) {
    if (predictor != nullptr) return std::make_unique<PredictorSource>(*predictor);
    return std::make_unique<TableSource>(table, oracle);
}

}  // namespace roomwise::app
