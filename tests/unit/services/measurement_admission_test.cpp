#include "services/measurement_admission.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace roomwise::services {
namespace {

using namespace std::chrono;
using ::testing::HasSubstr;

const domain::Timestamp kNow = sys_days{year{2026} / December / 14} + hours(9);

TEST(MeasurementAdmission, AdmitsThePastAndALittleSkew) {
    EXPECT_FALSE(admit_measurement(3, true, kNow - hours(24 * 30), kNow));
    EXPECT_FALSE(admit_measurement(3, true, kNow + seconds(300), kNow));
    EXPECT_FALSE(admit_measurement(3, true, kNow, kNow));
}

TEST(MeasurementAdmission, RefusesAnUnknownDoor) {
    auto v = admit_measurement(42, false, kNow, kNow);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->reason, MeasurementRejection::kUnknownDoor);
    EXPECT_THAT(v->message, HasSubstr("42"));
    EXPECT_EQ(to_string(v->reason), "unknown_door");
}

TEST(MeasurementAdmission, RefusesTheFutureNamingTheValue) {
    auto v = admit_measurement(3, true, kNow + seconds(301), kNow);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->reason, MeasurementRejection::kInFuture);
    EXPECT_THAT(v->message, HasSubstr("2026-12-14T09:05:01"));
    EXPECT_EQ(to_string(v->reason), "future");
}

TEST(MeasurementAdmission, RefusesBeforeTheHorizonAndOlderThanTheMaximumAge) {
    auto v = admit_measurement(3, true, domain::Timestamp{} + seconds(59), kNow);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->reason, MeasurementRejection::kTooOld);
    EXPECT_THAT(v->message, HasSubstr("horizon"));
    v = admit_measurement(3, true, kNow - hours(24 * 32), kNow);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->reason, MeasurementRejection::kTooOld);
    MeasurementAdmissionConfig c;
    c.horizon = kNow - hours(1);
    EXPECT_TRUE(admit_measurement(3, true, kNow - hours(2), kNow, c));
    EXPECT_FALSE(admit_measurement(3, true, kNow - minutes(30), kNow, c));
}

}  // namespace
}  // namespace roomwise::services
