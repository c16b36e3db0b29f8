#include "app/malloc_tuning.hpp"

#include <gtest/gtest.h>

namespace roomwise::app {
namespace {

TEST(MallocTuning, TurnsTheThreadCacheOffWhenNothingIsSet) {
    EXPECT_EQ(tunables_without_thread_cache(std::nullopt), "glibc.malloc.tcache_count=0");
    EXPECT_EQ(tunables_without_thread_cache(""), "glibc.malloc.tcache_count=0");
}

TEST(MallocTuning, KeepsOtherTunables) {
    EXPECT_EQ(tunables_without_thread_cache("glibc.malloc.arena_max=4"),
              "glibc.malloc.arena_max=4:glibc.malloc.tcache_count=0");
}

TEST(MallocTuning, LeavesAUsersOwnThreadCacheSettingAlone) {
    EXPECT_EQ(tunables_without_thread_cache("glibc.malloc.tcache_count=7"), std::nullopt);
    EXPECT_EQ(tunables_without_thread_cache("glibc.malloc.arena_max=4:glibc.malloc.tcache_count=2"),
              std::nullopt);
    // Once re-executed with it, nothing is needed: no loop.
    const auto once = tunables_without_thread_cache(std::nullopt);
    ASSERT_TRUE(once.has_value());
    EXPECT_EQ(tunables_without_thread_cache(*once), std::nullopt);
    // A name that only starts like it is another tunable.
    EXPECT_EQ(tunables_without_thread_cache("glibc.malloc.tcache_count_x=1"),
              "glibc.malloc.tcache_count_x=1:glibc.malloc.tcache_count=0");
}

}  // namespace
}  // namespace roomwise::app
