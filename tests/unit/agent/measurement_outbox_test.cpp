#include <gtest/gtest.h>

#include "robot_agent/measurement_outbox.hpp"

namespace roomwise::agent {
namespace {

using namespace std::chrono_literals;

TEST(MeasurementOutbox, KeepsMeasurementsUntilAcknowledged) {
    MeasurementOutbox box(1000, 3s);
    const std::chrono::steady_clock::time_point t0{};
    const auto a = box.add({1, {}, true});
    const auto b = box.add({2, {}, false});
    EXPECT_EQ(a, 1000U);
    EXPECT_EQ(b, 1001U);

    auto first = box.take_due(t0);
    ASSERT_EQ(first.size(), 2U);
    EXPECT_EQ(first[0].observation.door_id, 1);
    EXPECT_TRUE(box.take_due(t0 + 1s).empty()) << "sent, not yet due again";

    box.acknowledge({a});
    EXPECT_EQ(box.size(), 1U);
    auto resent = box.take_due(t0 + 3s);
    ASSERT_EQ(resent.size(), 1U) << "unacknowledged measurements are resent";
    EXPECT_EQ(resent[0].id, b);

    // A reconnect: everything pending goes out again at once.
    box.mark_all_unsent();
    auto after_reconnect = box.take_due(t0 + 3500ms);
    ASSERT_EQ(after_reconnect.size(), 1U);
    EXPECT_EQ(after_reconnect[0].id, b);

    box.acknowledge({b, 424242});
    EXPECT_EQ(box.size(), 0U);
    EXPECT_TRUE(box.take_due(t0 + 1h).empty());
}

TEST(MeasurementOutbox, DropsTheOldestWhenFull) {
    MeasurementOutbox box(1, 1s, 2);
    box.add({1, {}, true});
    box.add({2, {}, true});
    box.add({3, {}, true});
    EXPECT_EQ(box.size(), 2U);
    EXPECT_EQ(box.dropped(), 1U);
    const auto due = box.take_due({});
    ASSERT_EQ(due.size(), 2U);
    EXPECT_EQ(due[0].observation.door_id, 2);
}

}  // namespace
}  // namespace roomwise::agent
