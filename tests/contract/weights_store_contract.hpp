#pragma once

// The contract every services::WeightsStore keeps (docs/architecture.md "Ports"), checked on
// the in-memory store and on PostgreSQL. A Backend:
//   struct Backend {
//       /// A fresh store that has never been written.
//       services::WeightsStore& make();
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Memory, WeightsStoreContract, ::testing::Types<Backend>);

#include <gtest/gtest.h>

#include <cmath>

#include "services/ports/weights_store.hpp"
#include "task_store_contract.hpp"

namespace roomwise::contract {

template <class Backend>
class WeightsStoreContract : public ::testing::Test {
protected:
    Backend backend_;
};

TYPED_TEST_SUITE_P(WeightsStoreContract);

/// A model with every field away from its default.
inline domain::CostModel changed_model() {
    domain::CostModel m;
    m.execute = {1.5, 0.02, 11.0, 2.5, 25.0};
    m.door = {1.25, 0.002, 0.5, 900.0};
    m.station = {0.75, 0.06};
    m.thresholds = {15.0, 12.0, 90.0, false};
    return m;
}

inline void expect_same(const domain::CostModel& a, const domain::CostModel& b) {
    EXPECT_DOUBLE_EQ(a.execute.battery, b.execute.battery);
    EXPECT_DOUBLE_EQ(a.execute.waiting, b.execute.waiting);
    EXPECT_DOUBLE_EQ(a.execute.possibility, b.execute.possibility);
    EXPECT_DOUBLE_EQ(a.execute.priority, b.execute.priority);
    EXPECT_DOUBLE_EQ(a.execute.threshold, b.execute.threshold);
    EXPECT_DOUBLE_EQ(a.door.battery, b.door.battery);
    EXPECT_DOUBLE_EQ(a.door.time, b.door.time);
    EXPECT_DOUBLE_EQ(a.door.possibility, b.door.possibility);
    EXPECT_DOUBLE_EQ(a.door.is_used, b.door.is_used);
    EXPECT_DOUBLE_EQ(a.station.battery, b.station.battery);
    EXPECT_DOUBLE_EQ(a.station.time, b.station.time);
    EXPECT_DOUBLE_EQ(a.thresholds.charging_battery_pct, b.thresholds.charging_battery_pct);
    EXPECT_DOUBLE_EQ(a.thresholds.reserve_battery_pct, b.thresholds.reserve_battery_pct);
    EXPECT_DOUBLE_EQ(a.thresholds.charge_target_pct, b.thresholds.charge_target_pct);
    EXPECT_EQ(a.thresholds.gather_enabled, b.thresholds.gather_enabled);
}

TYPED_TEST_P(WeightsStoreContract, DefaultsUntilTheFirstUpdateThenTheWholeModel) {
    auto& store = this->backend_.make();
    expect_same(store.get(), domain::CostModel{});
    ASSERT_TRUE(store.update(changed_model(), at(1)).ok());
    expect_same(store.get(), changed_model());
    auto again = changed_model();
    again.execute.threshold = 30.0;
    again.thresholds.gather_enabled = true;
    ASSERT_TRUE(store.update(again, at(2)).ok());
    expect_same(store.get(), again);
}

TYPED_TEST_P(WeightsStoreContract, AThresholdOutsidePercentChangesNothing) {
    auto& store = this->backend_.make();
    ASSERT_TRUE(store.update(changed_model(), at(1)).ok());
    for (double bad : {-1.0, 100.5, std::nan("")}) {
        auto m = domain::CostModel{};
        m.execute.battery = 9.0;  // written before the thresholds: must not stay
        m.thresholds.reserve_battery_pct = bad;
        EXPECT_TRUE(absl::IsInvalidArgument(store.update(m, at(2)))) << bad;
        expect_same(store.get(), changed_model());
    }
}

REGISTER_TYPED_TEST_SUITE_P(WeightsStoreContract, DefaultsUntilTheFirstUpdateThenTheWholeModel,
                            AThresholdOutsidePercentChangesNothing);

}  // namespace roomwise::contract
