#include "prediction/shared_predictor.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "prediction/predictor_factory.hpp"
#include "synthetic_traces.hpp"

namespace roomwise::prediction {
namespace {

using namespace testing;

TEST(SharedPredictor, IsTheModelBehindTheAllocatorsLookup) {
    auto model = make_predictor("pooled", {});
    ASSERT_TRUE(model.ok());
    SharedPredictor shared(std::move(*model));
    std::vector<domain::Measurement> ms;
    for (auto t = at(0, 0); t < at(5, 0); t += minutes(10)) {
        ms.push_back({.door_id = 1, .measured_at = t, .open = open_10_to_12_on_weekdays(t)});
    }
    shared.rebuild(ms);
    const domain::OpenPossibilityLookup& lookup = shared;
    EXPECT_GT(lookup.possibility(1, at(7, 11)), 0.85);
    EXPECT_LT(lookup.possibility(1, at(7, 13)), 0.15);
    // Expected at 12:00, arriving within +-1 h: half the window open.
    const double around = lookup.possibility_around(1, at(7, 12), hours(1));
    EXPECT_GT(around, 0.35);
    EXPECT_LT(around, 0.65);
    EXPECT_EQ(shared.name(), "pooled");
}

TEST(SharedPredictor, ReadersAndAWriterAtOnce) {
    auto model = make_predictor("auto", {});
    ASSERT_TRUE(model.ok());
    SharedPredictor shared(std::move(*model));
    std::thread writer([&] {
        for (auto t = at(0, 0); t < at(3, 0); t += minutes(10)) {
            domain::Measurement m{
                .door_id = 1, .measured_at = t, .open = open_10_to_12_on_weekdays(t)};
            shared.observe({&m, 1});
        }
    });
    double sum = 0;
    for (int i = 0; i < 2000; ++i) sum += shared.possibility_around(1, at(3, 11), minutes(5));
    writer.join();
    EXPECT_GE(sum, 0.0);
    EXPECT_GT(shared.possibility(1, at(3, 11)), 0.8);
}

TEST(OpenPossibilityLookup, TheDefaultWindowIsTheInstant) {
    struct Fixed final : domain::OpenPossibilityLookup {
        double possibility(domain::DoorId, domain::Timestamp at) const override {
            return at == testing::at(0, 12) ? 0.7 : 0.1;
        }
    } fixed;
    EXPECT_DOUBLE_EQ(fixed.possibility_around(1, at(0, 12), hours(1)), 0.7);
}

}  // namespace
}  // namespace roomwise::prediction
