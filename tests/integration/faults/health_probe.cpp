// A minimal grpc.health.v1 client for the fault tests (grpc_health_probe is not packaged in
// Debian): prints SERVING / NOT_SERVING / UNKNOWN / SERVICE_UNKNOWN and exits 0 only on SERVING.
// The request and response are encoded by hand through the generic stub, so no health proto has
// to be compiled: HealthCheckRequest{service = ""} is empty, HealthCheckResponse is field 1, an
// enum varint.
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: roomwise_health_probe HOST:PORT\n");
        return 2;
    }
    auto channel = grpc::CreateChannel(argv[1], grpc::InsecureChannelCredentials());
    grpc::GenericStub stub(channel);
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(3));
    grpc::ByteBuffer request;  // empty message
    {
        grpc::Slice empty;
        request = grpc::ByteBuffer(&empty, 1);
    }
    grpc::ByteBuffer response;
    grpc::Status status;
    bool done = false;
    std::mutex mu;
    std::condition_variable cv;
    stub.UnaryCall(&ctx, "/grpc.health.v1.Health/Check", grpc::StubOptions(), &request, &response,
                   [&](grpc::Status s) {
                       std::lock_guard lock(mu);
                       status = std::move(s);
                       done = true;
                       cv.notify_one();
                   });
    {
        std::unique_lock lock(mu);
        cv.wait(lock, [&] { return done; });
    }
    if (!status.ok()) {
        std::printf("ERROR %d %s\n", static_cast<int>(status.error_code()),
                    status.error_message().c_str());
        return 3;
    }
    std::vector<grpc::Slice> slices;
    (void)response.Dump(&slices);
    std::string bytes;
    for (const auto& s : slices) bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
    int value = 0;  // absent field = UNKNOWN
    if (bytes.size() >= 2 && bytes[0] == 0x08) value = static_cast<unsigned char>(bytes[1]);
    static const char* kNames[] = {"UNKNOWN", "SERVING", "NOT_SERVING", "SERVICE_UNKNOWN"};
    std::printf("%s\n", value >= 0 && value <= 3 ? kNames[value] : "UNKNOWN");
    return value == 1 ? 0 : 1;
}
