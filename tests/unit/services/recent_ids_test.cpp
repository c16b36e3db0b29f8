#include "services/recent_ids.hpp"

#include <gtest/gtest.h>

namespace roomwise::services {
namespace {

TEST(RecentIds, RemembersWhatWasAddedOnce) {
    RecentIds ids(4);
    EXPECT_FALSE(ids.contains(7));
    EXPECT_TRUE(ids.add(7));
    EXPECT_TRUE(ids.contains(7));
    EXPECT_FALSE(ids.add(7));
    EXPECT_EQ(ids.size(), 1u);
}

TEST(RecentIds, ForgetsTheOldestWhenFull) {
    RecentIds ids(3);
    for (std::uint64_t id : {1, 2, 3}) ASSERT_TRUE(ids.add(id));
    EXPECT_TRUE(ids.add(4));  // forgets 1
    EXPECT_FALSE(ids.contains(1));
    EXPECT_TRUE(ids.contains(2));
    EXPECT_TRUE(ids.contains(4));
    EXPECT_FALSE(ids.add(3));  // still remembered: no eviction
    EXPECT_TRUE(ids.add(5));   // forgets 2, then 3 is the oldest
    EXPECT_FALSE(ids.contains(2));
    EXPECT_TRUE(ids.add(6));
    EXPECT_FALSE(ids.contains(3));
    EXPECT_TRUE(ids.contains(4) && ids.contains(5) && ids.contains(6));
    EXPECT_EQ(ids.size(), 3u);
}

}  // namespace
}  // namespace roomwise::services
