#pragma once

namespace roomwise::vda5050 {

/// The one place that says which VDA 5050 version Roomwise speaks: 2.1.0 (the schemas in
/// vda5050_bridge/schemas/ are that version's). `version` field of every message.
inline constexpr const char* kProtocolVersion = "2.1.0";
/// The topic level of the major version ("v2" for 2.x.y), VDA 5050 section 6.5.
inline constexpr const char* kMajorVersion = "v2";

}  // namespace roomwise::vda5050
