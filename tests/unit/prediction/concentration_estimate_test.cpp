#include "prediction/concentration_estimate.hpp"

#include <gtest/gtest.h>

#include <random>

namespace roomwise::prediction {
namespace {

TEST(ConcentrationEstimate, UnitsThatDifferOnlyByChancePoolFully) {
    std::mt19937_64 rng(1);
    std::binomial_distribution<int> draw(20, 0.4);
    std::vector<std::vector<UnitCounts>> slots(24);
    for (auto& units : slots) {
        for (int i = 0; i < 10; ++i) units.push_back({static_cast<double>(draw(rng)), 20.0});
    }
    const auto k = estimate_concentration(slots, 0.5, 200.0);
    ASSERT_TRUE(k.has_value());
    EXPECT_GT(*k, 50.0);
}

TEST(ConcentrationEstimate, UnitsThatReallyDifferPoolLittle) {
    // Half the units always open, half always closed: K near its minimum.
    std::vector<std::vector<UnitCounts>> slots(24);
    for (auto& units : slots) {
        for (int i = 0; i < 10; ++i) units.push_back({i % 2 == 0 ? 20.0 : 0.0, 20.0});
    }
    const auto k = estimate_concentration(slots, 0.5, 200.0);
    ASSERT_TRUE(k.has_value());
    EXPECT_LT(*k, 1.0);
}

TEST(ConcentrationEstimate, NothingToEstimateFrom) {
    // One unit per slot, or one measurement per unit: no information on K.
    EXPECT_FALSE(estimate_concentration({{{3, 5}}, {{1, 5}}}, 0.5, 200.0).has_value());
    EXPECT_FALSE(estimate_concentration({{{1, 1}, {0, 1}}}, 0.5, 200.0).has_value());
}

}  // namespace
}  // namespace roomwise::prediction
