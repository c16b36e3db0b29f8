#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "nlohmann/json.hpp"
#include "vda5050_bridge/message_counter.hpp"
#include "vda5050_bridge/mqtt_client.hpp"
#include "vda5050_bridge/schema_validator.hpp"
#include "vda5050_bridge/topics.hpp"

namespace roomwise::vda5050 {

/// Publishes messages of a vehicle's topics: each is validated against its schema first (a
/// message of ours that fails is a bug: logged, counted, not sent), then sent with the topic's
/// QoS and retained flag. Hands out the per-topic headerIds. Thread-safe.
class MessagePublisher {
public:
    MessagePublisher(MqttClient& client, std::shared_ptr<const SchemaValidator> validator,
                     MessageCounter& counter)
        : client_(client), validator_(std::move(validator)), counter_(counter) {}

    /// The next headerId of `topic` for `vehicle` (0, 1, 2, ...).
    [[nodiscard]] uint32_t next_header_id(const VehicleId& vehicle, Topic topic);
    absl::Status publish(const VehicleId& vehicle, Topic topic, const nlohmann::json& message);
    /// The message as it would be sent (for a last will).
    [[nodiscard]] absl::StatusOr<OutgoingMessage> prepare(const VehicleId& vehicle, Topic topic,
                                                          const nlohmann::json& message);

private:
    MqttClient& client_;
    std::shared_ptr<const SchemaValidator> validator_;
    MessageCounter& counter_;
    std::mutex mu_;
    std::map<std::pair<std::string, int>, uint32_t> header_ids_;
};

}  // namespace roomwise::vda5050
