#include "app/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace roomwise::app {
namespace {

absl::StatusOr<Config> parse(std::vector<const char*> args, std::vector<std::string> env = {}) {
    args.insert(args.begin(), "roomwise-server");
    return parse_config(static_cast<int>(args.size()), args.data(), env);
}

TEST(ConfigIdleRetryFloor, DefaultsToTwoWallSeconds) {
    auto c = parse({});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(c->idle_retry_floor_wall_s, 2.0);
}

TEST(ConfigIdleRetryFloor, FlagSetsItIncludingZero) {
    auto c = parse({"--idle-retry-floor-wall-s", "0.1"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(c->idle_retry_floor_wall_s, 0.1);
    c = parse({"--idle-retry-floor-wall-s=0"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(c->idle_retry_floor_wall_s, 0.0);
}

TEST(ConfigIdleRetryFloor, FlagWinsOverEnvironment) {
    auto c = parse({}, {"ROOMWISE_IDLE_RETRY_FLOOR_WALL_S=0.5"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(c->idle_retry_floor_wall_s, 0.5);
    c = parse({"--idle-retry-floor-wall-s", "0.25"}, {"ROOMWISE_IDLE_RETRY_FLOOR_WALL_S=0.5"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(c->idle_retry_floor_wall_s, 0.25);
}

TEST(ConfigIdleRetryFloor, RejectsNegativeTooLargeAndNonNumbers) {
    for (const char* v : {"-0.1", "3601", "abc", "1s", "nan", ""}) {
        auto c = parse({"--idle-retry-floor-wall-s", v});
        ASSERT_FALSE(c.ok()) << v;
        EXPECT_EQ(c.status().code(), absl::StatusCode::kInvalidArgument) << v;
        EXPECT_NE(std::string(c.status().message()).find("idle-retry-floor-wall-s"),
                  std::string::npos)
            << c.status();
    }
}

TEST(ConfigIdleRetryFloor, ListedInUsage) {
    EXPECT_NE(usage().find("--idle-retry-floor-wall-s"), std::string::npos);
    EXPECT_NE(usage().find("ROOMWISE_IDLE_RETRY_FLOOR_WALL_S"), std::string::npos);
}

// Issue 19: ingest and robot presence get connections of their own, so a robot's task request
// never queues behind them in the pool.
TEST(ConfigIngestPool, DefaultsToTwoAndZeroSharesTheMainPool) {
    auto c = parse({});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(c->db_ingest_pool_size, 2);
    c = parse({"--db-ingest-pool-size", "0"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(c->db_ingest_pool_size, 0);
    c = parse({}, {"ROOMWISE_DB_INGEST_POOL_SIZE=3"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(c->db_ingest_pool_size, 3);
    EXPECT_FALSE(parse({"--db-ingest-pool-size", "-1"}).ok());
    EXPECT_NE(usage().find("--db-ingest-pool-size"), std::string::npos);
}

// Issue 14: the default "var" was relative to the working directory, so a server started in
// another folder silently opened a fresh, empty database.
TEST(ConfigDataDir, DefaultDoesNotDependOnTheWorkingDirectory) {
    auto c = parse({}, {"HOME=/home/ada"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(c->data_dir, "/home/ada/.local/share/roomwise");
    c = parse({}, {"HOME=/home/ada", "XDG_DATA_HOME=/data"});
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->data_dir, "/data/roomwise");
    c = parse({}, {"XDG_DATA_HOME=relative"});  // not absolute: ignored, as the XDG spec says
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->data_dir, "/var/lib/roomwise");
    c = parse({"--data-dir", "var"}, {"HOME=/home/ada"});
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->data_dir, "var");  // given: used as given (and logged as an absolute path)
}

// Issue 20: CLI11 parses the command line; the layers keep their order (flags > env > file).
TEST(ConfigLayers, FlagWinsOverEnvironmentWhichWinsOverFile) {
    const auto path = std::filesystem::temp_directory_path() / "roomwise_config_layers.yaml";
    std::ofstream(path) << "speed: 2\nlease-seconds: 30\nslot-minutes: 30\n";
    const std::string config = "--config=" + path.string();
    auto c = parse({config.c_str()});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(c->speed, 2.0);
    EXPECT_DOUBLE_EQ(c->lease_seconds, 30.0);
    c = parse({config.c_str()}, {"ROOMWISE_SPEED=3", "ROOMWISE_LEASE_SECONDS=40"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(c->speed, 3.0);
    EXPECT_DOUBLE_EQ(c->lease_seconds, 40.0);
    c = parse({"--speed", "4", config.c_str()}, {"ROOMWISE_SPEED=3", "ROOMWISE_LEASE_SECONDS=40"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(c->speed, 4.0);
    EXPECT_DOUBLE_EQ(c->lease_seconds, 40.0);
    EXPECT_EQ(c->slot_minutes, 30);
    // The file named by the environment when no flag names one.
    c = parse({}, {"ROOMWISE_CONFIG=" + path.string()});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(c->speed, 2.0);
    std::filesystem::remove(path);
}

TEST(ConfigLayers, UnknownFlagAndStrayArgumentAreErrorsNamingThem) {
    auto c = parse({"--speed", "2", "--no-such-flag", "1"});
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(std::string(c.status().message()).find("unknown flag"), std::string::npos)
        << c.status();
    EXPECT_NE(std::string(c.status().message()).find("--no-such-flag"), std::string::npos)
        << c.status();
    c = parse({"stray"});
    ASSERT_FALSE(c.ok());
    EXPECT_NE(std::string(c.status().message()).find("stray"), std::string::npos) << c.status();
    c = parse({"--speed"});  // a value is missing
    ASSERT_FALSE(c.ok());
    EXPECT_NE(std::string(c.status().message()).find("speed"), std::string::npos) << c.status();
}

TEST(ConfigLayers, HelpIsTheUsage) {
    auto c = parse({"--help"});
    ASSERT_FALSE(c.ok());
    EXPECT_TRUE(absl::IsNotFound(c.status()));
    EXPECT_NE(std::string(c.status().message()).find("--grpc-listen"), std::string::npos);
}

}  // namespace
}  // namespace roomwise::app
