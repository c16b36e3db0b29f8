#include "gateway/query_string.hpp"

#include <gtest/gtest.h>

namespace roomwise::gateway {
namespace {

std::string one(std::string_view query, const std::string& key) {
    auto q = parse_query_string(query);
    EXPECT_TRUE(q.has_value()) << query;
    if (!q) return "<error>";
    auto it = q->find(key);
    return it == q->end() ? "<missing>" : it->second;
}

// Issue 14: httplib split "robotId=zzz=r1" into "r1" and "pageToken=====" into "".
TEST(QueryStringTest, AValueIsEverythingAfterTheFirstEquals) {
    EXPECT_EQ(one("robotId=zzz=r1", "robotId"), "zzz=r1");
    EXPECT_EQ(one("pageToken=====", "pageToken"), "====");
    EXPECT_EQ(one("pageToken=garbage=", "pageToken"), "garbage=");
    EXPECT_EQ(one("a=1&b=2", "b"), "2");
}

TEST(QueryStringTest, PercentAndPlusAreDecoded) {
    EXPECT_EQ(one("robotId=robot%2D1", "robotId"), "robot-1");
    EXPECT_EQ(one("d=a+b%20c", "d"), "a b c");
    EXPECT_EQ(one("k%3D=v%26w", "k="), "v&w");
}

TEST(QueryStringTest, EmptyPairsAndBareKeys) {
    auto q = parse_query_string("&&a&b=&");
    ASSERT_TRUE(q);
    EXPECT_EQ(q->size(), 2u);
    EXPECT_EQ(q->find("a")->second, "");
    EXPECT_EQ(q->find("b")->second, "");
    EXPECT_TRUE(parse_query_string("")->empty());
}

TEST(QueryStringTest, RepeatedKeysAreKept) {
    auto q = parse_query_string("s=1&s=2");
    ASSERT_TRUE(q);
    EXPECT_EQ(q->count("s"), 2u);
}

TEST(QueryStringTest, AMalformedEscapeIsAnError) {
    EXPECT_FALSE(parse_query_string("a=%"));
    EXPECT_FALSE(parse_query_string("a=%4"));
    EXPECT_FALSE(parse_query_string("a=%zz"));
    EXPECT_FALSE(percent_decode("%g0"));
    EXPECT_EQ(percent_decode("%41%42"), "AB");
}

}  // namespace
}  // namespace roomwise::gateway
