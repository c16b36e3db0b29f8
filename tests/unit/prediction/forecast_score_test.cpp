#include "prediction/forecast_score.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace roomwise::prediction {
namespace {

TEST(ForecastScore, KnownNumbers) {
    ForecastScore s;
    s.add(0.8, true);   // (0.2)^2 = 0.04, -ln 0.8
    s.add(0.3, false);  // 0.09, -ln 0.7
    s.add(0.6, false);  // 0.36, -ln 0.4, wrong side of 0.5
    EXPECT_EQ(s.count(), 3);
    EXPECT_NEAR(s.brier(), (0.04 + 0.09 + 0.36) / 3, 1e-12);
    EXPECT_NEAR(s.log_loss(), -(std::log(0.8) + std::log(0.7) + std::log(0.4)) / 3, 1e-12);
    EXPECT_NEAR(s.binary_error(), 1.0 / 3, 1e-12);
    EXPECT_EQ(s.calibration()[8].count, 1);
    EXPECT_EQ(s.calibration()[8].opened, 1);
    EXPECT_EQ(s.calibration()[6].count, 1);
    EXPECT_EQ(s.calibration()[3].count, 1);
}

TEST(ForecastScore, LogLossIsClippedAndOneIsTheLastBin) {
    ForecastScore s;
    s.add(1.0, false);
    EXPECT_NEAR(s.log_loss(), -std::log(ForecastScore::kLogLossEpsilon), 1e-12);
    EXPECT_EQ(s.calibration()[9].count, 1);
    EXPECT_TRUE(std::isnan(ForecastScore{}.brier()));
}

}  // namespace
}  // namespace roomwise::prediction
