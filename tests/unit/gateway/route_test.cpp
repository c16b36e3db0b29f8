#include "gateway/route.hpp"

#include <gtest/gtest.h>

namespace roomwise::gateway {
namespace {

TEST(Route, MatchesLiteralPath) {
    auto r = Route::parse("GET", "/v1/tasks");
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->match("/v1/tasks"));
    EXPECT_FALSE(r->match("/v1/tasks/1"));
    EXPECT_FALSE(r->match("/v1/task"));
    EXPECT_FALSE(r->match("/v1/tasks:chain"));
}

TEST(Route, BindsVariables) {
    auto r = Route::parse("GET", "/v1/tasks/{id}");
    ASSERT_TRUE(r);
    auto m = r->match("/v1/tasks/42");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->at("id"), "42");
    EXPECT_FALSE(r->match("/v1/tasks/"));
    EXPECT_FALSE(r->match("/v1/tasks/42/x"));
    EXPECT_EQ(r->variables(), std::vector<std::string>{"id"});
}

TEST(Route, CustomVerb) {
    auto r = Route::parse("POST", "/v1/tasks/{id}:cancel");
    ASSERT_TRUE(r);
    auto m = r->match("/v1/tasks/7:cancel");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->at("id"), "7");
    EXPECT_FALSE(r->match("/v1/tasks/7"));
    EXPECT_FALSE(r->match("/v1/tasks/7:cancelx"));
    auto chain = Route::parse("POST", "/v1/tasks:chain");
    ASSERT_TRUE(chain);
    EXPECT_TRUE(chain->match("/v1/tasks:chain"));
    EXPECT_FALSE(chain->match("/v1/tasks"));
}

TEST(Route, RejectsMalformedTemplates) {
    EXPECT_FALSE(Route::parse("GET", "v1/tasks"));
    EXPECT_FALSE(Route::parse("GET", "/v1//tasks"));
    EXPECT_FALSE(Route::parse("GET", "/v1/{id"));
    EXPECT_FALSE(Route::parse("GET", "/v1/{name=shelves/*}"));
}

}  // namespace
}  // namespace roomwise::gateway
