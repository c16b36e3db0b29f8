#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <thread>

#include "api/convert.hpp"
#include "app/server_app.hpp"
#include "domain/clock.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "server_env.hpp"

namespace roomwise::api::testing {
namespace {

/// A server of its own in simulation mode (the shared one runs on the wall clock).
class SimClockTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("roomwise-simclock-" + std::to_string(::getpid()));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
        std::filesystem::permissions(dir_, std::filesystem::perms::all);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    v1::ClockInfo clock_of_a_server_at(double speed,
                                       std::optional<domain::Timestamp> epoch = std::nullopt,
                                       bool reset = false, absl::Status* start_status = nullptr) {
        app::Config c;
        c.sim_epoch = epoch;
        c.reset_sim_clock = reset;
        c.data_dir = dir_.string();
        c.embedded_pg_port = 0;
        c.grpc_listen = "127.0.0.1:0";
        c.http_listen = "";
        c.speed = speed;
        auto app = app::ServerApp::start(c);
        if (start_status != nullptr) {
            *start_status = app.status();
        } else {
            EXPECT_TRUE(app.ok()) << app.status();
        }
        if (!app.ok()) return {};
        auto stub = v1::EnvironmentService::NewStub(grpc::CreateChannel(
            "127.0.0.1:" + std::to_string((*app)->grpc_port()), grpc::InsecureChannelCredentials()));
        v1::ClockInfo info;
        auto ctx = context();
        EXPECT_TRUE(stub->GetClock(ctx.get(), v1::GetClockRequest{}, &info).ok());
        (*app)->stop();
        return info;
    }

    std::filesystem::path dir_;
};

domain::Timestamp sim_now(const v1::ClockInfo& c) {
    return domain::ScaledClock(from_proto(c.epoch()), c.speed(), from_proto(c.wall_anchor())).now();
}

TEST_F(SimClockTest, RestartContinuesTheSimulatedTime) {
    const auto first = clock_of_a_server_at(60);
    const auto before_restart = sim_now(first);
    const auto second = clock_of_a_server_at(60);
    EXPECT_EQ(from_proto(second.epoch()), from_proto(first.epoch()));
    EXPECT_EQ(from_proto(second.wall_anchor()), from_proto(first.wall_anchor()));
    EXPECT_GE(sim_now(second), before_restart) << "simulated time must not move backwards";

    // A new speed continues from the simulated time reached so far.
    const auto reached = sim_now(second);
    const auto third = clock_of_a_server_at(120);
    EXPECT_EQ(third.speed(), 120);
    EXPECT_GE(from_proto(third.epoch()), reached);
}

// Issue 14: a restart with the very same --sim-epoch turned the clock back to the epoch.
TEST_F(SimClockTest, RestartWithTheSameEpochContinuesAndAnEarlierOneNeedsTheResetFlag) {
    using namespace std::chrono_literals;
    const auto epoch = std::chrono::floor<std::chrono::seconds>(domain::wall_now()) - 24h;
    const auto first = clock_of_a_server_at(600, epoch);
    EXPECT_EQ(from_proto(first.epoch()), epoch);
    std::this_thread::sleep_for(50ms);  // 30 simulated s at 600x
    const auto before_restart = sim_now(first);
    const auto second = clock_of_a_server_at(600, epoch);
    EXPECT_EQ(from_proto(second.wall_anchor()), from_proto(first.wall_anchor()));
    EXPECT_GE(sim_now(second), before_restart) << "simulated time must not move backwards";

    absl::Status refused;
    clock_of_a_server_at(600, epoch - 1h, false, &refused);
    EXPECT_TRUE(absl::IsFailedPrecondition(refused)) << refused;
    EXPECT_NE(refused.message().find("--reset-sim-clock"), std::string_view::npos) << refused;

    const auto reset = clock_of_a_server_at(600, epoch - 1h, true);
    EXPECT_EQ(from_proto(reset.epoch()), epoch - 1h);
    EXPECT_LT(sim_now(reset), before_restart);
}

}  // namespace
}  // namespace roomwise::api::testing
