#include "vda5050_bridge/message_publisher.hpp"

#include "spdlog/spdlog.h"

namespace roomwise::vda5050 {

uint32_t MessagePublisher::next_header_id(const VehicleId& vehicle, Topic topic) {
    std::lock_guard lock(mu_);
    return header_ids_[{topic_name(vehicle, topic), static_cast<int>(topic)}]++;
}

absl::StatusOr<OutgoingMessage> MessagePublisher::prepare(const VehicleId& vehicle, Topic topic,
                                                          const nlohmann::json& message) {
    if (auto st = validator_->validate(topic, message); !st.ok()) {
        counter_.refused_to_publish(topic);
        spdlog::error("not publishing an invalid {} for {}: {}", topic_suffix(topic),
                      vehicle.serial_number, std::string(st.message()));
        return st;
    }
    const auto rules = topic_rules(topic);
    return OutgoingMessage{topic_name(vehicle, topic),
                           message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                           rules.qos, rules.retained};
}

absl::Status MessagePublisher::publish(const VehicleId& vehicle, Topic topic,
                                       const nlohmann::json& message) {
    auto m = prepare(vehicle, topic, message);
    if (!m.ok()) return m.status();
    return client_.publish(*m);
}

}  // namespace roomwise::vda5050
