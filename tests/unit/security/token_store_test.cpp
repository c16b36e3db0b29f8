#include "security/token_store.hpp"

#include <gtest/gtest.h>

namespace roomwise::security {
namespace {

TEST(Sha256, KnownVector) {
    // FIPS 180-2 example "abc".
    EXPECT_EQ(sha256_hex("abc"),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(TokenStore, FindsTokensByDigestOrPlainEntry) {
    const auto yaml =
        "tokens:\n"
        "  - {name: alice, role: operator, sha256: " +
        sha256_hex("alice-token-0123456789") +
        "}\n"
        "  - {name: dash, role: viewer, token: viewer-token-0123456789}\n"
        "  - {name: fleet, role: robot, token: robot-token-0123456789, robot_ids: [sim-*]}\n"
        "  - {name: robot-9, role: robot, token: robot9-token-0123456789}\n";
    auto store = TokenStore::parse(yaml, "t.yaml");
    ASSERT_TRUE(store.ok()) << store.status();
    EXPECT_EQ(store->size(), 4u);

    auto alice = store->find("alice-token-0123456789");
    ASSERT_TRUE(alice);
    EXPECT_EQ(alice->name, "alice");
    EXPECT_EQ(alice->role, Role::kOperator);

    auto dash = store->find("viewer-token-0123456789");
    ASSERT_TRUE(dash);
    EXPECT_EQ(dash->role, Role::kViewer);

    auto fleet = store->find("robot-token-0123456789");
    ASSERT_TRUE(fleet);
    EXPECT_EQ(fleet->robot_ids, std::vector<std::string>{"sim-*"});
    auto r9 = store->find("robot9-token-0123456789");
    ASSERT_TRUE(r9);
    EXPECT_EQ(r9->robot_ids, std::vector<std::string>{"robot-9"});  // default: its name

    EXPECT_FALSE(store->find("alice-token-012345678"));    // one character short
    EXPECT_FALSE(store->find("alice-token-01234567890"));  // one too many
    EXPECT_FALSE(store->find(""));
    EXPECT_FALSE(store->find(sha256_hex("alice-token-0123456789")));  // the digest is no token
}

TEST(TokenStore, RejectsBadFilesWithTheEntryAndValue) {
    auto err = [](const std::string& yaml) {
        auto s = TokenStore::parse(yaml, "t.yaml");
        EXPECT_FALSE(s.ok()) << yaml;
        return std::string(s.status().message());
    };
    EXPECT_NE(err("nothing: here").find("'tokens' list"), std::string::npos);
    EXPECT_NE(err("tokens: [{name: a, role: admin, token: aaaaaaaaaaaaaaaaaaaa}]")
                  .find("invalid role 'admin'"),
              std::string::npos);
    EXPECT_NE(err("tokens: [{name: a, role: viewer, token: short}]").find("at least 16"),
              std::string::npos);
    EXPECT_NE(
        err("tokens: [{name: a, role: viewer, sha256: abc}]").find("64 hex digits, got 'abc'"),
        std::string::npos);
    EXPECT_NE(err("tokens: [{name: a, role: viewer}]").find("'sha256' or 'token' is missing"),
              std::string::npos);
    EXPECT_NE(
        err("tokens: [{role: viewer, token: aaaaaaaaaaaaaaaaaaaa}]").find("'name' is missing"),
        std::string::npos);
    EXPECT_NE(err("tokens: [{name: a, role: viewer, token: aaaaaaaaaaaaaaaaaaaa},"
                  " {name: a, role: viewer, token: bbbbbbbbbbbbbbbbbbbb}]")
                  .find("entry 2: name 'a' is used twice"),
              std::string::npos);
    EXPECT_NE(err("tokens: [{name: a, role: viewer, token: aaaaaaaaaaaaaaaaaaaa, robot_ids: [x]}]")
                  .find("robot tokens only"),
              std::string::npos);
    EXPECT_NE(err("tokens: [{name: a, role: viewer, tokn: aaaaaaaaaaaaaaaaaaaa}]")
                  .find("unknown key 'tokn'"),
              std::string::npos);
    EXPECT_NE(err("tokens: [").find("t.yaml"), std::string::npos);
}

TEST(BearerToken, ParsesTheAuthorizationValue) {
    EXPECT_EQ(bearer_token("Bearer abc"), "abc");
    EXPECT_EQ(bearer_token("bearer   abc  "), "abc");
    EXPECT_EQ(bearer_token("BEARER abc"), "abc");
    EXPECT_FALSE(bearer_token("Basic YWxhZGRpbjpvcGVuc2VzYW1l"));
    EXPECT_FALSE(bearer_token("Bearer "));
    EXPECT_FALSE(bearer_token("Bearer"));
    EXPECT_FALSE(bearer_token("abc"));
}

}  // namespace
}  // namespace roomwise::security
