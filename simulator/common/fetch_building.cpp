#include "common/fetch_building.hpp"

#include <grpcpp/grpcpp.h>

#include <chrono>

#include "common/backoff.hpp"
#include "common/proto_convert.hpp"
#include "common/shutdown.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "spdlog/spdlog.h"

namespace roomwise::common {

std::optional<domain::BuildingMap> fetch_building(const std::string& address,
                                       const std::shared_ptr<grpc::Channel>& channel,
                                       unsigned backoff_seed) {
    auto stub = roomwise::v1::EnvironmentService::NewStub(channel);
    Backoff backoff(std::chrono::milliseconds(200), std::chrono::milliseconds(5000), backoff_seed);
    bool warned = false;
    while (!Shutdown::requested()) {
        grpc::ClientContext ctx;
        ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
        roomwise::v1::Building b;
        const auto status = stub->GetBuilding(&ctx, roomwise::v1::GetBuildingRequest{}, &b);
        if (status.ok()) {
            auto building = from_proto(b);
            if (building.ok()) return std::move(*building);
            spdlog::error("the server's building is unusable: {}",
                          std::string(building.status().message()));
            return std::nullopt;
        }
        if (!warned) {
            spdlog::warn("waiting for the server at {} ({})", address, status.error_message());
            warned = true;
        }
        Shutdown::wait_for(backoff.next());
    }
    return std::nullopt;
}

}  // namespace roomwise::common
