// The agent resends a task result the server refused (ack ok = false, as the server answers
// while its database is away) until the server acknowledges it, and then stops.
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "common/shutdown.hpp"
#include "robot_agent/robot_session.hpp"
#include "roomwise/v1/robot_link.grpc.pb.h"

namespace roomwise::agent {
namespace {

namespace v1 = roomwise::v1;
using Clock = std::chrono::steady_clock;

/// RobotLink that hands out one task without goals (the robot rejects it at once: a failed
/// result), refuses the first `refusals` results and acknowledges the rest.
class ScriptedLink final : public v1::RobotLink::Service {
public:
    explicit ScriptedLink(int refusals) : refusals_(refusals) {}

    grpc::Status Connect(
        grpc::ServerContext*,
        grpc::ServerReaderWriter<v1::ServerMessage, v1::RobotMessage>* stream) override {
        v1::RobotMessage m;
        while (stream->Read(&m)) {
            v1::ServerMessage out;
            if (m.has_hello()) {
                out.mutable_welcome()->set_robot_id(m.hello().robot_id());
                out.mutable_welcome()->set_lease_seconds(60);
            } else if (m.has_task_request()) {
                std::lock_guard lock(mu_);
                if (!task_given_) {
                    task_given_ = true;
                    out.mutable_goal()->add_task_ids(42);
                    out.mutable_goal()->set_type(v1::TASK_TYPE_EXECUTE);
                    out.mutable_goal()->set_attempt_token(7);
                } else {
                    out.mutable_no_task()->set_reason("nothing");
                    out.mutable_no_task()->set_retry_after_seconds(600);
                }
            } else {
                auto* ack = out.mutable_ack();
                ack->set_seq(m.seq());
                ack->set_ok(true);
                if (m.has_result()) {
                    std::lock_guard lock(mu_);
                    results_.push_back({m.result().attempt_token(), Clock::now()});
                    if (static_cast<int>(results_.size()) <= refusals_) {
                        ack->set_ok(false);
                        ack->set_error("database unreachable");
                    }
                    cv_.notify_all();
                }
            }
            if (!stream->Write(out)) break;
        }
        return grpc::Status::OK;
    }

    struct Received {
        std::int64_t attempt_token;
        Clock::time_point at;
    };
    /// Waits until `n` results arrived (or the timeout); returns what arrived.
    std::vector<Received> wait_for_results(std::size_t n, std::chrono::seconds timeout) {
        std::unique_lock lock(mu_);
        cv_.wait_for(lock, timeout, [&] { return results_.size() >= n; });
        return results_;
    }

private:
    const int refusals_;
    std::mutex mu_;
    std::condition_variable cv_;
    bool task_given_ = false;
    std::vector<Received> results_;
};

TEST(AgentSession, ResendsARefusedResultUntilAcknowledged) {
    ScriptedLink link(2);  // refused twice, stored the third time
    grpc::ServerBuilder builder;
    int port = 0;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.RegisterService(&link);
    auto server = builder.BuildAndStart();
    ASSERT_TRUE(server);
    ASSERT_GT(port, 0);

    SessionConfig sc;
    sc.tick = std::chrono::milliseconds(20);
    RobotConfig rc;
    rc.robot_id = "robot-resend";
    auto channel = make_robot_channel("127.0.0.1:" + std::to_string(port), true);
    ASSERT_TRUE(channel.ok()) << channel.status();
    auto no_sim = make_robot_channel("127.0.0.1:1", true);  // nothing listens: doors retry
    ASSERT_TRUE(no_sim.ok());
    RobotSession session(sc, rc, domain::Pose2{1.0, 1.0, 0.0}, 90.0, *channel, *no_sim);
    std::thread runner([&] { session.run(); });

    const auto got = link.wait_for_results(3, std::chrono::seconds(20));
    ASSERT_EQ(got.size(), 3u) << "the refused result was not sent again";
    for (const auto& r : got) EXPECT_EQ(r.attempt_token, 7);  // the same result each time
    // Not resent in a tight loop: the agent waits about a second after a refusal (a loose
    // lower bound; a slow machine only makes the gap longer).
    EXPECT_GE(got[1].at - got[0].at, std::chrono::milliseconds(500));
    EXPECT_GE(got[2].at - got[1].at, std::chrono::milliseconds(500));
    // Once acknowledged, it is not sent again.
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    EXPECT_EQ(link.wait_for_results(4, std::chrono::seconds(0)).size(), 3u);

    common::Shutdown::request_stop();
    runner.join();
    server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
}

}  // namespace
}  // namespace roomwise::agent
