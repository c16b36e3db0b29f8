#pragma once

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "app/server_app.hpp"

namespace roomwise::api::testing {

/// One real ServerApp per test executable (embedded PostgreSQL in a fresh temporary directory,
/// gRPC and HTTP on free loopback ports, wall clock at speed 1), registered as a gtest
/// Environment by server_env.cpp's main. The directory is removed at the end.
class ServerEnvironment : public ::testing::Environment {
public:
    void SetUp() override;
    void TearDown() override;

    static ServerEnvironment& get();

    /// Stops the server and starts a new one on the same data directory (new ports).
    void restart();

    [[nodiscard]] int grpc_port() const { return app_->grpc_port(); }
    [[nodiscard]] int http_port() const { return app_->http_port(); }
    /// A TCP channel to the gRPC port, e.g. for `v1::TaskService::NewStub`.
    [[nodiscard]] std::shared_ptr<grpc::Channel> channel() const;
    [[nodiscard]] const std::filesystem::path& data_dir() const { return root_; }

private:
    app::Config config() const;
    std::filesystem::path root_;
    std::unique_ptr<app::ServerApp> app_;
};

/// Changes the configuration the environment starts its server with (e.g. another dispatch
/// policy). Call it before the tests run: from a namespace-scope initializer of the test file.
void set_config_hook(std::function<void(app::Config&)> hook);

/// A client context with a deadline (seconds from now), so a hung server fails the test.
std::unique_ptr<grpc::ClientContext> context(int timeout_s = 10);

}  // namespace roomwise::api::testing
