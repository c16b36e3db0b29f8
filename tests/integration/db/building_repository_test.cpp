#include "db/building_repository.hpp"

#include "db/environment_repository.hpp"
#include "pg_fixture.hpp"

namespace roomwise::db::testing {
namespace {

class BuildingRepositoryTest : public PgTest {};

TEST_F(BuildingRepositoryTest, LoadIsIdempotent) {
    BuildingRepository repo(pool());
    auto first = repo.load_building(small_building());
    ASSERT_TRUE(first.ok()) << first.status();
    EXPECT_EQ(first->rooms, 2);
    EXPECT_EQ(first->doors, 2);
    EXPECT_EQ(first->stations, 1);
    EXPECT_EQ(first->open_possibilities, 2 * 7 * 24);
    auto second = repo.load_building(small_building());
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(second->rooms + second->doors + second->stations + second->open_possibilities, 0);

    const auto b = repo.read_building();
    ASSERT_EQ(b.rooms.size(), 2u);
    EXPECT_EQ(b.rooms[1].name, "meeting");
    EXPECT_DOUBLE_EQ(b.doors[0].init_open_possibility, 0.8);
    EnvironmentRepository env(pool());
    const auto slots = env.list_open_possibilities({1, 2});
    ASSERT_EQ(slots.size(), 24u);
    EXPECT_EQ(slots[10].slot_start, std::chrono::hours{10});
    EXPECT_EQ(slots[23].slot_end, std::chrono::hours{24});
    EXPECT_DOUBLE_EQ(slots[10].possibility, 0.8);
}

TEST_F(BuildingRepositoryTest, ChangedPriorUpdatesOnlyUnlearnedSlots) {
    BuildingRepository repo(pool());
    ASSERT_TRUE(repo.load_building(small_building()).ok());
    constexpr Statement kLearn{
        "learn",
        "UPDATE open_possibilities SET opened = 1, total = 1, possibility = 0.84"
        " WHERE door_id = 1 AND weekday = 1 AND slot_start = '09:00'"};
    pool().acquire()->exec(kLearn);
    auto b = small_building();
    b.doors[0].init_open_possibility = 0.5;
    auto r = repo.load_building(b);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->doors, 1);
    EXPECT_EQ(r->open_possibilities, 7 * 24 - 1);
    const auto slots = EnvironmentRepository(pool()).list_open_possibilities({1, 1});
    EXPECT_DOUBLE_EQ(slots[9].possibility, 0.84);
    EXPECT_DOUBLE_EQ(slots[9].init_possibility, 0.8);
    EXPECT_DOUBLE_EQ(slots[8].possibility, 0.5);
}

TEST_F(BuildingRepositoryTest, FailedLoadLeavesDatabaseUnchanged) {
    BuildingRepository repo(pool());
    auto b = small_building();
    b.doors.push_back({3, "door to nowhere", {0, 0}, 99, 0.5});  // room 99 does not exist
    auto r = repo.load_building(b);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(absl::IsFailedPrecondition(r.status())) << r.status();
    EXPECT_TRUE(repo.read_building().rooms.empty());
    EXPECT_TRUE(absl::IsInvalidArgument(repo.load_building(small_building(), 7).status()));
}

}  // namespace
}  // namespace roomwise::db::testing
