#pragma once

namespace roomwise::vda5050 {

/// The official VDA 5050 2.1.0 schemas (vda5050_bridge/schemas/*.schema), embedded at build time.
extern const char* const kSchema_order;
extern const char* const kSchema_instantActions;
extern const char* const kSchema_state;
extern const char* const kSchema_visualization;
extern const char* const kSchema_connection;
extern const char* const kSchema_factsheet;

}  // namespace roomwise::vda5050
