#pragma once

#include <cstddef>
#include <memory>
#include <string_view>
#include <variant>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"
#include "vda5050_bridge/schema_validator.hpp"

namespace roomwise::vda5050 {

/// Limits on what a peer may send before it is even parsed.
struct DecoderLimits {
    std::size_t max_payload_bytes = 1 << 20;  ///< a state of a large order is ~100 kB
    int max_depth = 32;                       ///< the schemas nest at most 6 deep
};

/// `text` safe for a log line: bytes outside printable ASCII as \xNN, at most `max_bytes` kept
/// (hostile payloads end up in parser messages).
[[nodiscard]] std::string printable(std::string_view text, std::size_t max_bytes = 300);

/// Why a message was rejected, for the metric's label. kUnusable: schema-valid, but beyond what
/// the mapping can forward (a factsheet string longer than the server keeps, a number 1e400).
enum class RejectReason { kTooLarge, kNotJson, kTooDeep, kSchema, kWrongVehicle, kUnusable };
[[nodiscard]] const char* to_string(RejectReason r);

/// A rejected message: the reason kind and the text to log.
struct Rejection {
    RejectReason reason = RejectReason::kNotJson;
    std::string message;
};

/// Turns an MQTT payload into a schema-valid JSON document or a Rejection; never throws, never
/// recurses unboundedly (the depth is checked while parsing).
class MessageDecoder {
public:
    MessageDecoder(std::shared_ptr<const SchemaValidator> validator, DecoderLimits limits = {})
        : validator_(std::move(validator)), limits_(limits) {}

    /// Decode and validate `payload` as a message of `topic`.
    [[nodiscard]] std::variant<nlohmann::json, Rejection> decode(Topic topic,
                                                                 std::string_view payload) const;

private:
    std::shared_ptr<const SchemaValidator> validator_;
    DecoderLimits limits_;
};

}  // namespace roomwise::vda5050
