// A gRPC client for the security test: connects like the agent and the simulator do
// (common::make_server_channel: TLS, client certificate, bearer token) and makes one kind of
// call, printing the outcome as "<STATUS_CODE> <message>" (OK on success). Commands:
//   list                 TaskService.ListTasks
//   submit               TaskService.SubmitTask (an execute task at (5, 10))
//   hello ROBOT_ID       RobotLink.Connect, then Hello: OK once the Welcome arrives
//   flood N              N ListTasks calls: prints "ok=<n> exhausted=<n> retry-after=<s>"
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "common/flags.hpp"
#include "common/server_connection.hpp"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "roomwise/v1/tasks.grpc.pb.h"

namespace {

namespace v1 = roomwise::v1;

const char* code_name(grpc::StatusCode c) {
    static const char* kNames[] = {"OK",
                                   "CANCELLED",
                                   "UNKNOWN",
                                   "INVALID_ARGUMENT",
                                   "DEADLINE_EXCEEDED",
                                   "NOT_FOUND",
                                   "ALREADY_EXISTS",
                                   "PERMISSION_DENIED",
                                   "RESOURCE_EXHAUSTED",
                                   "FAILED_PRECONDITION",
                                   "ABORTED",
                                   "OUT_OF_RANGE",
                                   "UNIMPLEMENTED",
                                   "INTERNAL",
                                   "UNAVAILABLE",
                                   "DATA_LOSS",
                                   "UNAUTHENTICATED"};
    const int i = static_cast<int>(c);
    return i >= 0 && i <= 16 ? kNames[i] : "UNKNOWN";
}

void deadline(grpc::ClientContext& ctx, int s) {
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(s));
}

int report(const grpc::Status& s) {
    std::cout << code_name(s.error_code()) << " " << s.error_message() << "\n";
    return s.ok() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    std::string server = "127.0.0.1:50051";
    roomwise::common::ServerConnection connection;
    roomwise::common::FlagParser parser("roomwise_security_probe");
    parser.add("server", &server, "server gRPC address");
    roomwise::common::add_connection_flags(parser, &connection);
    // The flags end at the first word that is not one; the rest is the command.
    int first = 1;
    while (first < argc && std::string(argv[first]).rfind("--", 0) == 0) first += 2;
    if (auto s = parser.parse(std::min(first, argc), argv); !s.ok() || first >= argc) {
        std::cerr
            << "usage: roomwise_security_probe [--server A] [--tls-ca F] [--tls-client-cert F "
               "--tls-client-key F] [--token T] list|submit|hello ID|flood N\n";
        return 2;
    }
    const std::string command = argv[first];
    auto channel = roomwise::common::make_server_channel(server, connection);
    if (!channel.ok()) {
        std::cout << "BAD_FLAGS " << channel.status().message() << "\n";
        return 2;
    }
    auto tasks = v1::TaskService::NewStub(*channel);

    if (command == "list" || command == "submit") {
        grpc::ClientContext ctx;
        deadline(ctx, 10);
        if (command == "list") {
            v1::ListTasksRequest req;
            req.set_page_size(5);
            v1::ListTasksResponse resp;
            return report(tasks->ListTasks(&ctx, req, &resp));
        }
        v1::SubmitTaskRequest req;
        req.mutable_target()->set_x(5);
        req.mutable_target()->set_y(10);
        req.set_priority(3);
        req.set_description("security probe");
        v1::Task t;
        return report(tasks->SubmitTask(&ctx, req, &t));
    }
    if (command == "flood" && first + 1 < argc) {
        const int n = std::stoi(argv[first + 1]);
        int ok = 0;
        int exhausted = 0;
        std::string retry_after = "-";
        for (int i = 0; i < n; ++i) {
            grpc::ClientContext ctx;
            deadline(ctx, 10);
            v1::ListTasksRequest req;
            req.set_page_size(1);
            v1::ListTasksResponse resp;
            const auto s = tasks->ListTasks(&ctx, req, &resp);
            if (s.ok()) ++ok;
            if (s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED) {
                ++exhausted;
                const auto& trailers = ctx.GetServerTrailingMetadata();
                if (auto it = trailers.find("retry-after"); it != trailers.end()) {
                    retry_after.assign(it->second.data(), it->second.size());
                }
            }
        }
        std::cout << "ok=" << ok << " exhausted=" << exhausted << " retry-after=" << retry_after
                  << "\n";
        return 0;
    }
    if (command == "hello" && first + 1 < argc) {
        auto link = v1::RobotLink::NewStub(*channel);
        grpc::ClientContext ctx;
        deadline(ctx, 10);
        auto stream = link->Connect(&ctx);
        v1::RobotMessage m;
        m.set_seq(1);
        m.mutable_hello()->set_robot_id(argv[first + 1]);
        m.mutable_hello()->set_battery(80);
        stream->Write(m);
        v1::ServerMessage reply;
        while (stream->Read(&reply)) {
            if (reply.has_welcome()) {
                std::cout << "OK welcome " << reply.welcome().robot_id() << "\n";
                ctx.TryCancel();
                (void)stream->Finish();
                return 0;
            }
        }
        return report(stream->Finish());
    }
    std::cerr << "unknown command '" << command << "'\n";
    return 2;
}
