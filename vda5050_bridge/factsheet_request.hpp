#pragma once

#include <chrono>
#include <optional>

namespace roomwise::vda5050 {

/// When the bridge asks a vehicle for its factsheet with the instant action factsheetRequest
/// (VDA 5050 6.8.1, 6.15). A vehicle publishes its factsheet retained, so the broker normally
/// hands it over as soon as the bridge subscribes; a vehicle online for `wait` without one
/// having arrived (the broker lost it, or the vehicle publishes it only on request) is asked,
/// and asked again every `every` until one arrives.
struct FactsheetRequestPolicy {
    std::chrono::steady_clock::duration wait = std::chrono::seconds(2);
    std::chrono::steady_clock::duration every = std::chrono::seconds(30);
};

/// Whether to send factsheetRequest now. `online_since`: when the vehicle last went ONLINE
/// (nullopt: it is not online); `last_request`: the last factsheetRequest sent since then.
[[nodiscard]] inline bool factsheet_request_due(
    const FactsheetRequestPolicy& policy, bool have_factsheet,
    std::optional<std::chrono::steady_clock::time_point> online_since,
    std::optional<std::chrono::steady_clock::time_point> last_request,
    std::chrono::steady_clock::time_point now) {
    if (have_factsheet || !online_since || now - *online_since < policy.wait) return false;
    return !last_request || now - *last_request >= policy.every;
}

}  // namespace roomwise::vda5050
