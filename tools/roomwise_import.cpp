// roomwise-import: imports a building's door history (door-contact or access-control logs) into
// a running server through ImportMeasurements, so its occupancy model starts warm.
//
//   roomwise-import --file FILE [--door ID] [--source NAME] [--offset-s S] [--server ADDR]
//                   [--batch N] [--token T]
//
// FILE holds '<unix seconds> <0|1>' lines (one door: give --door) or CSV 'door_id,timestamp,open'
// (the formats of roomwise-predict-eval). Every line becomes a reading whose id is
// '<door>:<unix seconds>', so importing the same file again stores nothing twice. One progress
// line per batch. Exit status: 0, 1 when the server refused a call or rejected readings, 2 on
// bad flags or an unreadable file.
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "common/flags.hpp"
#include "predict_eval/door_trace.hpp"
#include "roomwise/v1/environment.grpc.pb.h"

namespace v1 = roomwise::v1;

namespace {

constexpr const char* kUsage =
    "usage: roomwise-import --file FILE [--door ID] [--source NAME] [--offset-s S]\n"
    "                       [--server 127.0.0.1:50051] [--batch 5000] [--token T]\n"
    "  --file FILE      '<unix seconds> <0|1>' per line (one door, needs --door) or CSV\n"
    "                   'door_id,timestamp,open'\n"
    "  --door ID        the building's door id of a two-column file\n"
    "  --source NAME    names the log; ids are unique within it [the file's name]\n"
    "  --offset-s S     added to every timestamp (files that count from 0) [0]\n"
    "  --batch N        readings per call, 1..10000 [5000]\n"
    "  --token T        bearer token when the server has auth on (or ROOMWISE_TOKEN)\n";

int usage_error(const std::string& message) {
    std::cerr << "roomwise-import: " << message << "\n" << kUsage;
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string server = "127.0.0.1:50051", file, source, token;
    long offset_s = 0, door = 0, batch = 5000;
    roomwise::common::FlagParser parser("roomwise-import",
                                        roomwise::common::FlagParser::Environment::kIgnore);
    parser.add("file", &file, "trace file");
    parser.add("door", &door, "door id of a two-column file");
    parser.add("source", &source, "name of the log");
    parser.add("offset-s", &offset_s, "added to every timestamp");
    parser.add("server", &server, "server gRPC address");
    parser.add("batch", &batch, "readings per call");
    parser.add("token", &token, "bearer token");
    if (auto s = parser.parse(argc, argv); !s.ok()) return usage_error(std::string(s.message()));
    if (parser.help_requested()) {
        std::cout << kUsage;
        return 0;
    }
    if (file.empty()) return usage_error("--file is required");
    if (batch < 1 || batch > 10000) return usage_error("--batch must be 1..10000");
    const std::string path = file;
    std::ifstream in(path);
    if (!in) return usage_error("cannot read '" + path + "'");
    std::stringstream text;
    text << in.rdbuf();
    auto traces = roomwise::tools::parse_trace(text.str(), path, static_cast<int>(door), offset_s);
    if (!traces.ok()) {
        std::cerr << "roomwise-import: " << traces.status().message() << "\n";
        return 2;
    }
    if (source.empty()) source = std::filesystem::path(path).filename().string();
    if (token.empty()) {
        if (const char* t = std::getenv("ROOMWISE_TOKEN")) token = t;
    }

    std::vector<v1::HistoryReading> readings;
    for (const auto& trace : *traces) {
        for (const auto& row : trace.rows) {
            const auto s = std::chrono::duration_cast<std::chrono::seconds>(row.at.time_since_epoch());
            v1::HistoryReading r;
            r.set_id(std::to_string(trace.door) + ":" + std::to_string(s.count()));
            r.set_door_id(trace.door);
            r.mutable_measured_at()->set_seconds(s.count());
            r.set_open(row.open);
            readings.push_back(std::move(r));
        }
    }
    auto stub = v1::EnvironmentService::NewStub(
        grpc::CreateChannel(server, grpc::InsecureChannelCredentials()));
    const std::size_t calls = (readings.size() + static_cast<std::size_t>(batch) - 1) /
                              static_cast<std::size_t>(batch);
    long stored = 0, duplicates = 0, rejected = 0;
    for (std::size_t c = 0; c < calls; ++c) {
        v1::ImportMeasurementsRequest req;
        req.set_source(source);
        const std::size_t begin = c * static_cast<std::size_t>(batch);
        const std::size_t end = std::min(readings.size(), begin + static_cast<std::size_t>(batch));
        for (std::size_t i = begin; i < end; ++i) *req.add_readings() = readings[i];
        grpc::ClientContext ctx;
        ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
        if (!token.empty()) ctx.AddMetadata("authorization", "Bearer " + token);
        v1::ImportMeasurementsResponse resp;
        const auto st = stub->ImportMeasurements(&ctx, req, &resp);
        if (!st.ok()) {
            std::cerr << "roomwise-import: batch " << c + 1 << "/" << calls << " refused: "
                      << st.error_message() << "\n";
            return 1;
        }
        stored += resp.stored();
        duplicates += resp.duplicates();
        rejected += resp.rejected_size();
        for (int i = 0; i < std::min(resp.rejected_size(), 3); ++i) {
            std::cerr << "  rejected " << resp.rejected(i).id() << " (" << resp.rejected(i).reason()
                      << "): " << resp.rejected(i).message() << "\n";
        }
        std::printf("batch %zu/%zu: %zu readings, stored %d, duplicates %d, rejected %d\n", c + 1,
                    calls, end - begin, resp.stored(), resp.duplicates(), resp.rejected_size());
        std::fflush(stdout);
    }
    std::printf("imported '%s' (source '%s'): %zu readings, stored %ld, duplicates %ld, rejected %ld\n",
                path.c_str(), source.c_str(), readings.size(), stored, duplicates, rejected);
    return rejected > 0 ? 1 : 0;
}
