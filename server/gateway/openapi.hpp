#pragma once

#include <string>
#include <vector>

#include "gateway/gateway.hpp"

namespace roomwise::gateway {

/// An OpenAPI 3.0 document for the bindings, built from their protobuf descriptors: one path per
/// route, path variables and query parameters from the request message, JSON schemas per the
/// proto3 JSON mapping, and the AIP-193 error shape.
[[nodiscard]] std::string build_openapi(const std::vector<Gateway::Binding>& bindings);

}  // namespace roomwise::gateway
