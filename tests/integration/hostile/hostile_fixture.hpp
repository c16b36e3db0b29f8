#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <httplib.h>

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "roomwise/v1/environment.grpc.pb.h"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "roomwise/v1/tasks.grpc.pb.h"
#include "roomwise/v1/weights.grpc.pb.h"
#include "server_env.hpp"

namespace roomwise::api::testing {

using json = nlohmann::json;

// Points of the default office (simulator/worlds/office).
inline constexpr double kRoom1X = 3.0, kRoom1Y = 4.0;          // inside room 1
inline constexpr double kRoom2X = 9.0, kRoom2Y = 4.0;          // inside room 2
inline constexpr double kCorridorX = 10.0, kCorridorY = 10.0;  // corridor: no room

/// The strings every text field is fed: SQL injection, quoting, escapes, format strings.
const std::vector<std::string>& injection_strings();

struct Reply {
    int status = 0;
    json body;
    std::string raw;
    httplib::Headers headers;
};

/// Stubs for every service and an HTTP client on the same server; gather tasks off so only the
/// tasks a test submits are handed out. Helpers assert the documented error shapes and that the
/// tables did not change.
class HostileTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    // --- gRPC ---
    /// Every task, paged through ListTasks (proves the tasks table is there and readable).
    std::vector<v1::Task> all_tasks();
    std::size_t count_tasks() { return all_tasks().size(); }
    std::size_t count_measurements();
    v1::Task get_task(std::int64_t id);
    grpc::Status submit(double x, double y, int priority, const std::string& description,
                        v1::Task* out);
    v1::Task submit_ok(double x = kRoom1X, double y = kRoom1Y);
    void cancel_all_pending();
    /// The status carries `code` and a message naming `part` (a field or value).
    static void expect_grpc_error(const grpc::Status& st, grpc::StatusCode code,
                                  const std::string& part);
    /// A normal request over gRPC and HTTP still succeeds.
    void expect_still_serving();

    // --- HTTP ---
    Reply http_get(const std::string& path);
    Reply http_post(const std::string& path, const std::string& body);
    Reply http_put(const std::string& path, const std::string& body);
    static Reply reply(const httplib::Result& r);
    /// AIP-193: {"error":{"code":http,"status":status,"message":"...part...","details":[]}}.
    static void expect_http_error(const Reply& r, int http_status, const std::string& status,
                                  const std::string& part);

    std::unique_ptr<v1::TaskService::Stub> tasks_;
    std::unique_ptr<v1::EnvironmentService::Stub> env_;
    std::unique_ptr<v1::WeightsService::Stub> weights_;
    std::unique_ptr<v1::RobotLink::Stub> link_;
    std::unique_ptr<httplib::Client> http_;
    v1::Weights original_weights_;
};

/// A robot speaking the RobotLink stream by hand.
class RawRobot {
public:
    RawRobot(v1::RobotLink::Stub& stub, std::string id, int timeout_s = 60);

    const std::string& id() const { return id_; }
    std::uint64_t send(v1::RobotMessage m);
    /// Sends Hello and reads the Welcome; false when the stream ended instead.
    bool connect(double battery = 60.0);
    /// Reads until a message that is not an Ack, or until the Ack of `ack_seq` when given.
    std::optional<v1::ServerMessage> next(std::optional<std::uint64_t> ack_seq = std::nullopt);
    /// Requests a task at (10, 10) and returns the goal (nullopt for NoTask or a closed stream).
    std::optional<v1::TaskGoal> request_task(double battery = 60.0);
    /// Reads until the Ack of `seq`; how many Acks with ok = true it saw on the way (inclusive).
    int count_acks_until(std::uint64_t seq);
    grpc::Status finish();

private:
    std::string id_;
    std::unique_ptr<grpc::ClientContext> ctx_;
    std::unique_ptr<grpc::ClientReaderWriter<v1::RobotMessage, v1::ServerMessage>> stream_;
    std::uint64_t seq_ = 0;
};

v1::RobotMessage hello_message(const std::string& id, double battery);
v1::RobotMessage task_request_message(double battery);
v1::RobotMessage result_message(const v1::TaskGoal& goal, std::int64_t token, bool succeeded);

}  // namespace roomwise::api::testing
