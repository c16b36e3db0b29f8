#include "db/environment_repository.hpp"

#include "db/building_repository.hpp"
#include "db/weights_repository.hpp"
#include "pg_fixture.hpp"

namespace roomwise::db::testing {
namespace {

class EnvironmentRepositoryTest : public PgTest {
protected:
    void SetUp() override {
        PgTest::SetUp();
        ASSERT_TRUE(BuildingRepository(pool()).load_building(small_building()).ok());
    }
};

TEST_F(EnvironmentRepositoryTest, StationsAndRobots) {
    EnvironmentRepository env(pool());
    ASSERT_TRUE(env.update_station_state(1, domain::StationStatus::kCharging, "r1", 42.0,
                                         domain::Seconds{120}, at())
                    .ok());
    auto s = env.list_stations();
    EXPECT_EQ(s[0].status, domain::StationStatus::kCharging);
    EXPECT_DOUBLE_EQ(s[0].remaining.count(), 120.0);
    EXPECT_TRUE(absl::IsNotFound(
        env.update_station_state(9, domain::StationStatus::kFree, std::nullopt, 0, {}, at())));
    EXPECT_TRUE(absl::IsInvalidArgument(
        env.update_station_state(1, domain::StationStatus::kFree, "r1", 0, {}, at())));

    ASSERT_TRUE(env.upsert_robot("r1", 93.0, {2, 4, 0.5}, true, at()).ok());
    ASSERT_TRUE(env.upsert_robot("r1", 90.0, {3, 4, 0.5}, true, at(1)).ok());
    ASSERT_TRUE(env.set_robot_connected("r1", false, at(2)).ok());
    auto robots = env.list_robots();
    ASSERT_EQ(robots.size(), 1u);
    EXPECT_EQ(robots[0].battery_pct, 90.0);
    EXPECT_DOUBLE_EQ(robots[0].pose->x_m, 3.0);
    EXPECT_FALSE(robots[0].connected);
    EXPECT_EQ(robots[0].last_seen, at(2));
    EXPECT_TRUE(absl::IsInvalidArgument(env.upsert_robot("r2", 150.0, {}, true, at())));
    EXPECT_EQ(env.list_rooms().size(), 2u);
}

TEST_F(EnvironmentRepositoryTest, SilentRobotsAreMarkedDisconnected) {
    EnvironmentRepository env(pool());
    ASSERT_TRUE(env.upsert_robot("quiet", 50.0, {1, 1, 0}, true, at()).ok());
    ASSERT_TRUE(env.upsert_robot("talking", 50.0, {2, 2, 0}, true, at(10)).ok());
    EXPECT_EQ(env.mark_stale_robots_disconnected(at(5)), 1);
    for (const auto& r : env.list_robots()) {
        EXPECT_EQ(r.connected, r.id == "talking") << r.id;
    }
    EXPECT_EQ(env.mark_stale_robots_disconnected(at(5)), 0) << "already disconnected";
}

TEST_F(EnvironmentRepositoryTest, WeightsRoundTrip) {
    WeightsRepository repo(pool());
    const domain::CostModel defaults;
    EXPECT_DOUBLE_EQ(repo.get().execute.threshold, defaults.execute.threshold);
    domain::CostModel m;
    m.execute.battery = 2.5;
    m.door.is_used = 7.0;
    m.station.time = 0.25;
    m.thresholds.gather_enabled = false;
    ASSERT_TRUE(repo.update(m, at()).ok());
    const auto got = repo.get();
    EXPECT_DOUBLE_EQ(got.execute.battery, 2.5);
    EXPECT_DOUBLE_EQ(got.door.is_used, 7.0);
    EXPECT_DOUBLE_EQ(got.station.time, 0.25);
    EXPECT_FALSE(got.thresholds.gather_enabled);
    m.thresholds.charging_battery_pct = 120;
    EXPECT_TRUE(absl::IsInvalidArgument(repo.update(m, at())));
    EXPECT_DOUBLE_EQ(repo.get().thresholds.charging_battery_pct, 10.0);  // rolled back
}

}  // namespace
}  // namespace roomwise::db::testing
