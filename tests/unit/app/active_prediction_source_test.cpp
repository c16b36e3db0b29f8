#include "app/active_prediction_source.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "domain/open_possibility_learning.hpp"
#include "prediction/predictor_factory.hpp"

namespace roomwise::app {
namespace {

using namespace std::chrono;
using namespace std::chrono_literals;

const domain::Timestamp kMonday10 = sys_days{year{2026} / June / 1} + 10h;

TEST(ActivePredictionSource, TheTableAnswersWithItsPosteriorAndNamesItselfOrTheOracle) {
    allocator::OpenPossibilityTable table;
    table.set_prior(1, 0.6);
    table.record(1, kMonday10, true);
    const auto source = make_active_prediction_source(nullptr, table, /*oracle=*/false);
    EXPECT_EQ(source->model(), "table");
    EXPECT_EQ(&source->lookup(), &table);
    EXPECT_DOUBLE_EQ(source->uncertainty(1, kMonday10), table.uncertainty(1, kMonday10));
    EXPECT_DOUBLE_EQ(source->uncertainty(1, kMonday10),
                     domain::learned_possibility_sd(0.6, 1, 1, 4.0));
    EXPECT_EQ(source->describe(1), "");
    EXPECT_EQ(make_active_prediction_source(nullptr, table, /*oracle=*/true)->model(), "oracle");
}

TEST(ActivePredictionSource, APredictorWinsOverTheTable) {
    allocator::OpenPossibilityTable table;
    auto model = prediction::make_predictor("pooled", prediction::PredictorConfig{});
    ASSERT_TRUE(model.ok()) << model.status();
    prediction::SharedPredictor predictor(std::move(*model));
    const std::vector<domain::Measurement> seen{{1, 3, std::nullopt, kMonday10, true, std::nullopt}};
    predictor.observe(seen);
    const auto source = make_active_prediction_source(&predictor, table, /*oracle=*/false);
    EXPECT_EQ(source->model(), "pooled");
    EXPECT_EQ(&source->lookup(), &predictor);
    EXPECT_DOUBLE_EQ(source->uncertainty(3, kMonday10), predictor.uncertainty(3, kMonday10));
    EXPECT_EQ(source->describe(3), predictor.describe(3));
}

}  // namespace
}  // namespace roomwise::app
