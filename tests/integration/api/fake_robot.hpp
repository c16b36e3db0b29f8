#pragma once

// A fake robot on the RobotLink stream and the messages it sends, and GetTask, for the API tests.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "roomwise/v1/robot_link.grpc.pb.h"
#include "roomwise/v1/tasks.grpc.pb.h"
#include "server_env.hpp"

namespace roomwise::api::testing {

using Stream = grpc::ClientReaderWriter<v1::RobotMessage, v1::ServerMessage>;

/// A fake robot: one Connect stream, messages numbered by `seq`.
class FakeRobot {
public:
    FakeRobot(v1::RobotLink::Stub& stub, std::string id)
        : id_(std::move(id)), ctx_(context(30)), stream_(stub.Connect(ctx_.get())) {}

    const std::string& id() const { return id_; }

    std::uint64_t send(v1::RobotMessage m) {
        m.set_seq(++seq_);
        EXPECT_TRUE(stream_->Write(m));
        return seq_;
    }

    /// Reads until a message that is not a plain Ack (or an Ack of `ack_seq` when given).
    std::optional<v1::ServerMessage> next(std::optional<std::uint64_t> ack_seq = std::nullopt) {
        v1::ServerMessage m;
        while (stream_->Read(&m)) {
            if (m.has_ack()) {
                if (ack_seq && m.ack().seq() == *ack_seq) return m;
                continue;
            }
            if (!ack_seq) return m;
        }
        return std::nullopt;
    }

    grpc::Status finish() {
        stream_->WritesDone();
        v1::ServerMessage m;
        while (stream_->Read(&m)) {
        }
        return stream_->Finish();
    }

private:
    std::string id_;
    std::unique_ptr<grpc::ClientContext> ctx_;
    std::unique_ptr<Stream> stream_;
    std::uint64_t seq_ = 0;
};

inline v1::RobotMessage hello(const std::string& id, double battery) {
    v1::RobotMessage m;
    m.mutable_hello()->set_robot_id(id);
    m.mutable_hello()->set_battery(battery);
    m.mutable_hello()->mutable_pose()->set_x(10.0);
    m.mutable_hello()->mutable_pose()->set_y(10.0);
    m.mutable_hello()->set_agent_version("api-test");
    return m;
}

inline v1::RobotMessage task_request(const std::string& id, double battery) {
    v1::RobotMessage m;
    m.mutable_task_request()->set_robot_id(id);
    m.mutable_task_request()->set_battery(battery);
    m.mutable_task_request()->mutable_pose()->set_x(10.0);  // the corridor in front of door 2
    m.mutable_task_request()->mutable_pose()->set_y(10.0);
    return m;
}

/// GetTask of `id`, expected to succeed.
inline v1::Task get_task(v1::TaskService::Stub& tasks, std::int64_t id) {
    v1::GetTaskRequest req;
    req.set_id(id);
    v1::Task t;
    auto st = tasks.GetTask(context().get(), req, &t);
    EXPECT_TRUE(st.ok()) << st.error_message();
    return t;
}

}  // namespace roomwise::api::testing
