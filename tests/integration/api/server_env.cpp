#include "server_env.hpp"

#include <unistd.h>

#include <chrono>
#include <random>

namespace roomwise::api::testing {
namespace {

ServerEnvironment* g_env = nullptr;

std::function<void(app::Config&)>& config_hook() {
    static std::function<void(app::Config&)> hook;  // constructed on first use: no init order
    return hook;
}

}  // namespace

app::Config ServerEnvironment::config() const {
    app::Config c;
    c.grpc_listen = "127.0.0.1:0";
    c.http_listen = "127.0.0.1:0";
    c.data_dir = root_.string();
    c.embedded_pg_port = 0;  // derived from the data directory: never shared with another cluster
    c.speed = 1.0;
    c.log_level = "warn";
    c.db_pool_size = 4;
    // These tests check the table's numbers (ListOpenPossibilities, door predictions, their
    // uncertainty); the default predictor (auto) runs in every e2e test, and a model here in
    // door_predictions_test (its hook).
    c.predictor = "table";
    if (config_hook()) config_hook()(c);
    return c;
}

void ServerEnvironment::SetUp() {
    std::random_device rd;
    root_ = std::filesystem::temp_directory_path() /
            ("roomwise-api-test-" + std::to_string(getpid()) + "-" + std::to_string(rd() % 100000));
    std::filesystem::create_directories(root_);
    // Running as root, PostgreSQL runs as `postgres`, which must reach the data directory.
    std::filesystem::permissions(root_, std::filesystem::perms::all);
    auto app = app::ServerApp::start(config());
    ASSERT_TRUE(app.ok()) << app.status();
    app_ = *std::move(app);
}

void ServerEnvironment::TearDown() {
    if (app_) app_->stop();
    app_.reset();
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
}

void ServerEnvironment::restart() {
    app_->stop();
    app_.reset();
    auto app = app::ServerApp::start(config());
    ASSERT_TRUE(app.ok()) << app.status();
    app_ = *std::move(app);
}

std::shared_ptr<grpc::Channel> ServerEnvironment::channel() const {
    return grpc::CreateChannel("127.0.0.1:" + std::to_string(grpc_port()),
                               grpc::InsecureChannelCredentials());
}

ServerEnvironment& ServerEnvironment::get() { return *g_env; }

void set_config_hook(std::function<void(app::Config&)> hook) { config_hook() = std::move(hook); }

std::unique_ptr<grpc::ClientContext> context(int timeout_s) {
    auto ctx = std::make_unique<grpc::ClientContext>();
    ctx->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(timeout_s));
    return ctx;
}

}  // namespace roomwise::api::testing

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    roomwise::api::testing::g_env = new roomwise::api::testing::ServerEnvironment;
    ::testing::AddGlobalTestEnvironment(roomwise::api::testing::g_env);  // gtest owns it
    return RUN_ALL_TESTS();
}
