#include "services/measurement_clock_check.hpp"

#include <gtest/gtest.h>

namespace roomwise::services {
namespace {

using namespace std::chrono;

const domain::Timestamp kNow = sys_days{year{2026} / December / 18} + hours(9);

TEST(MeasurementClockCheck, AcceptsThePastAndALittleSkew) {
    const MeasurementClockPolicy p;
    EXPECT_TRUE(check_measured_at(kNow - hours(24 * 30), kNow, p, "m").ok());
    EXPECT_TRUE(check_measured_at(kNow + seconds(300), kNow, p, "m").ok());
}

TEST(MeasurementClockCheck, RefusesTheFutureNamingFieldAndValue) {
    const MeasurementClockPolicy p;
    const auto st = check_measured_at(kNow + seconds(301), kNow, p, "measurements[3].measured_at");
    ASSERT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(st.message().find("measurements[3].measured_at"), std::string::npos) << st;
    EXPECT_NE(st.message().find("2026-12-18T09:05:01Z"), std::string::npos) << st;
}

TEST(MeasurementClockCheck, RefusesBeforeTheHorizon) {
    MeasurementClockPolicy p;
    const auto st = check_measured_at(domain::Timestamp{} + seconds(59), kNow, p, "measured_at");
    ASSERT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(st.message().find("1970-01-01T00:00:59Z"), std::string::npos) << st;
    EXPECT_NE(st.message().find("horizon 2000-01-01T00:00:00Z"), std::string::npos) << st;
    p.horizon = kNow - hours(1);
    EXPECT_FALSE(check_measured_at(kNow - hours(2), kNow, p, "measured_at").ok());
    EXPECT_TRUE(check_measured_at(kNow - minutes(30), kNow, p, "measured_at").ok());
}

}  // namespace
}  // namespace roomwise::services
