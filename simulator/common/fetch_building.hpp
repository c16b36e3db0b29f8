#pragma once

#include <grpcpp/channel.h>

#include <memory>
#include <optional>
#include <string>

#include "domain/building_map.hpp"

namespace roomwise::common {

/// The server's building (GetBuilding), asked again with back-off (seeded with
/// `backoff_seed`) until the server answers or a shutdown is requested; logs once while it
/// waits. Nullopt on shutdown or when the answer is no usable building (logged).
[[nodiscard]] std::optional<domain::BuildingMap> fetch_building(const std::string& address,
                                                     const std::shared_ptr<grpc::Channel>& channel,
                                                     unsigned backoff_seed);

}  // namespace roomwise::common
