// Malformed bytes on the wire: broken JSON on the gateway, garbage protobuf on raw gRPC methods,
// and floods of small HTTP requests.
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/support/byte_buffer.h>

#include <future>
#include <random>

#include "hostile_fixture.hpp"

namespace roomwise::api::testing {
namespace {

using Code = grpc::StatusCode;
using HostileWireTest = HostileTest;

TEST_F(HostileWireTest, MalformedJsonIsA400AndStoresNothing) {
    const auto before = count_tasks();
    const std::string nested_deep = std::string(100000, '[') + std::string(100000, ']');
    const std::string objects_deep = [] {
        std::string s;
        for (int i = 0; i < 5000; ++i) s += R"({"target":)";
        s += "1";
        for (int i = 0; i < 5000; ++i) s += "}";
        return s;
    }();
    const std::string bodies[] = {
        R"({"target": {"x": 3)",                          // truncated
        R"({"target": {"x": 3, "y": 4}, "priority": 3)",  // truncated at the end
        R"({"target": "here", "priority": 3})",           // wrong type: string for a message
        R"({"target": {"x": "three", "y": 4}, "priority": 3})",
        R"({"target": [3, 4], "priority": 3})",
        R"({"target": {"x": 3, "y": 4}, "priority": 3, "dependency": 99999999999999999999999})",
        R"({"target": {"x": 3, "y": 4}, "priority": 3, "earliestStart": "yesterday"})",
        R"({"target": {"x": 3, "y": 4}, "priority": 3, "earliestStart": "99999-01-01T00:00:00Z"})",
        R"({"target": {"x": 3, "y": 4, "z": 5}, "priority": 3})",  // unknown nested field
        R"({"target": {"x": 3, "y": 4}, "priority": 3, "__proto__": {}})",
        R"({"target": {"x": 3, "y": 4}, "priority": 3}garbage)",
        R"([{"target": {"x": 3, "y": 4}, "priority": 3}])",  // an array, not an object
        R"("just a string")",
        "null",
        "\xef\xbb\xbf{}\xff",
        std::string("{\"priority\":\0 3}", 15),
        nested_deep,
        objects_deep,
        R"({"priority": 3, "priority": 4, "target": {"x": 3, "y": 4}})",  // duplicate key
        R"({"target": {"x": 3, "y": 4, "x": 9}, "priority": 3})",         // nested duplicate
    };
    for (const auto& body : bodies) {
        auto r = http_post("/v1/tasks", body);
        expect_http_error(r, 400, "INVALID_ARGUMENT", "");
        if (r.status != 400) ADD_FAILURE() << "body: " << body.substr(0, 120);
    }
    // An empty body is {}: the service names the missing field.
    expect_http_error(http_post("/v1/tasks", ""), 400, "INVALID_ARGUMENT", "target is required");
    EXPECT_EQ(count_tasks(), before);
    expect_still_serving();
}

/// Sends `bytes` as the request of a unary method, bypassing the generated stubs.
grpc::Status raw_call(const std::shared_ptr<grpc::Channel>& channel, const std::string& method,
                      const std::string& bytes) {
    grpc::GenericStub stub(channel);
    grpc::Slice slice(bytes);
    grpc::ByteBuffer request(&slice, 1);
    grpc::ByteBuffer response;
    auto ctx = context();
    std::promise<grpc::Status> done;
    stub.UnaryCall(ctx.get(), method, grpc::StubOptions(), &request, &response,
                   [&done](grpc::Status s) { done.set_value(std::move(s)); });
    return done.get_future().get();
}

TEST_F(HostileWireTest, GarbageProtobufOnRawGrpcMethodsStoresNothing) {
    const auto before = count_tasks();
    const auto channel = ServerEnvironment::get().channel();
    std::mt19937 rng(20261213);
    std::vector<std::string> inputs = {
        std::string("\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff", 10),  // a varint that never ends
        std::string("\x0a\xff\xff\xff\xff\x0f", 6),  // field 1 claims a 4 GB length
        std::string("\x0a\x05\x09", 3),              // truncated submessage
        std::string("\x2a\x02\xc3\x28", 4),          // description (field 5): invalid UTF-8
        std::string("\x07", 1),                      // wire type 7 does not exist
        std::string("\x00", 1),                      // field number 0
    };
    for (int i = 0; i < 200; ++i) {
        std::string s(1 + rng() % 64, '\0');
        for (auto& c : s) c = static_cast<char>(rng());
        inputs.push_back(s);
    }
    const char* methods[] = {"/roomwise.v1.TaskService/SubmitTask",
                             "/roomwise.v1.TaskService/SubmitChain",
                             "/roomwise.v1.TaskService/CancelTask",
                             "/roomwise.v1.TaskService/ListTasks",
                             "/roomwise.v1.EnvironmentService/UpdateChargingStation",
                             "/roomwise.v1.WeightsService/UpdateWeights"};
    int unparsable = 0, rejected = 0;
    for (const auto* method : methods) {
        for (const auto& bytes : inputs) {
            const auto st = raw_call(channel, method, bytes);
            // Bytes that do not parse are refused by gRPC's own deserializer before any handler
            // (INTERNAL, empty message, gRPC 1.51); bytes that happen to parse are a message with
            // unknown fields skipped and meet the service's validation.
            if (st.error_code() == Code::INTERNAL) {
                ++unparsable;
                EXPECT_EQ(st.error_message(), "") << method << ": " << st.error_message();
            } else if (!st.ok()) {
                ++rejected;
                EXPECT_TRUE(st.error_code() == Code::INVALID_ARGUMENT ||
                            st.error_code() == Code::NOT_FOUND ||
                            st.error_code() == Code::FAILED_PRECONDITION)
                    << method << ": " << st.error_code() << " " << st.error_message();
            }
        }
    }
    EXPECT_GT(unparsable, 0);
    EXPECT_GT(rejected, 0);
    // An unknown method is UNIMPLEMENTED.
    EXPECT_EQ(raw_call(channel, "/roomwise.v1.TaskService/DropTables", "").error_code(),
              Code::UNIMPLEMENTED);
    // Garbage on the robot stream ends that stream only (the server sees an unreadable message
    // as the end of the stream; gRPC gives the handler no way to tell it from WritesDone).
    {
        grpc::GenericStub stub(channel);
        auto ctx = context();
        grpc::CompletionQueue cq;
        auto call = stub.PrepareCall(ctx.get(), "/roomwise.v1.RobotLink/Connect", &cq);
        void* tag = nullptr;
        bool ok = false;
        call->StartCall(reinterpret_cast<void*>(1));
        ASSERT_TRUE(cq.Next(&tag, &ok) && ok);
        grpc::Slice slice(std::string("\xff\xff\xff\xff", 4));
        grpc::ByteBuffer garbage(&slice, 1);
        call->Write(garbage, reinterpret_cast<void*>(2));
        ASSERT_TRUE(cq.Next(&tag, &ok));
        grpc::Status st;
        call->Finish(&st, reinterpret_cast<void*>(3));
        bool finished = false;
        while (cq.Next(&tag, &ok)) {
            if (tag == reinterpret_cast<void*>(3)) {
                finished = true;
                break;
            }
        }
        EXPECT_TRUE(finished);
        cq.Shutdown();
        while (cq.Next(&tag, &ok)) {
        }
    }
    EXPECT_EQ(count_tasks(), before);
    expect_still_serving();
}

TEST_F(HostileWireTest, ManySmallHttpRequestsAreServedOrThrottled) {
    constexpr int kRequests = 1000;
    int ok = 0, throttled = 0, other = 0;
    for (int i = 0; i < kRequests; ++i) {
        auto r =
            http_->Get(i % 2 == 0 ? "/v1/tasks?pageSize=1" : "/v1/nothing-" + std::to_string(i));
        if (!r) {
            ++other;
            continue;
        }
        if (r->status == 200 || r->status == 404) {
            ++ok;
        } else if (r->status == 429) {
            ++throttled;  // a rate limit answers 429 with Retry-After
            EXPECT_TRUE(r->has_header("Retry-After"));
        } else {
            ++other;
        }
    }
    EXPECT_EQ(other, 0);
    EXPECT_EQ(ok + throttled, kRequests);
    // Many clients at once, each with its own connection.
    std::vector<std::future<int>> clients;
    for (int c = 0; c < 4; ++c) {
        clients.push_back(std::async(std::launch::async, [] {
            httplib::Client cl("127.0.0.1", ServerEnvironment::get().http_port());
            cl.set_read_timeout(30, 0);
            int served = 0;
            for (int i = 0; i < 100; ++i) {
                auto r = cl.Get("/v1/rooms");
                if (r && (r->status == 200 || r->status == 429)) ++served;
            }
            return served;
        }));
    }
    for (auto& f : clients) EXPECT_EQ(f.get(), 100);
    std::this_thread::sleep_for(std::chrono::seconds(1));  // any Retry-After: 1 has passed
    expect_still_serving();
}

}  // namespace
}  // namespace roomwise::api::testing
