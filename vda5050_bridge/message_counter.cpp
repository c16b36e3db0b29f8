#include "vda5050_bridge/message_counter.hpp"

#include "absl/strings/str_cat.h"

namespace roomwise::vda5050 {

void MessageCounter::accepted(Topic topic) {
    std::lock_guard lock(mu_);
    ++accepted_[topic_suffix(topic)];
}

void MessageCounter::rejected(Topic topic, RejectReason reason) {
    std::lock_guard lock(mu_);
    ++rejected_[{topic_suffix(topic), to_string(reason)}];
}

void MessageCounter::refused_to_publish(Topic topic) {
    std::lock_guard lock(mu_);
    ++refused_[topic_suffix(topic)];
}

void MessageCounter::sensor_reading(bool measured) {
    std::lock_guard lock(mu_);
    ++(measured ? sensor_measured_ : sensor_repeated_);
}

void MessageCounter::sensor_rejected(RejectReason reason) {
    std::lock_guard lock(mu_);
    ++sensor_rejected_[to_string(reason)];
}

uint64_t MessageCounter::rejected_total() const {
    std::lock_guard lock(mu_);
    uint64_t n = 0;
    for (const auto& [k, v] : rejected_) n += v;
    return n;
}

uint64_t MessageCounter::accepted_count(Topic topic) const {
    std::lock_guard lock(mu_);
    auto it = accepted_.find(topic_suffix(topic));
    return it == accepted_.end() ? 0 : it->second;
}

std::string MessageCounter::exposition() const {
    std::lock_guard lock(mu_);
    std::string out =
        "# HELP roomwise_vda5050_messages_accepted_total VDA 5050 messages received that passed "
        "validation.\n"
        "# TYPE roomwise_vda5050_messages_accepted_total counter\n";
    for (const auto& [topic, n] : accepted_) {
        absl::StrAppend(&out, "roomwise_vda5050_messages_accepted_total{topic=\"", topic, "\"} ", n,
                        "\n");
    }
    absl::StrAppend(&out,
                    "# HELP roomwise_vda5050_messages_rejected_total VDA 5050 messages received "
                    "and rejected, by reason.\n"
                    "# TYPE roomwise_vda5050_messages_rejected_total counter\n");
    for (const auto& [key, n] : rejected_) {
        absl::StrAppend(&out, "roomwise_vda5050_messages_rejected_total{topic=\"", key.first,
                        "\",reason=\"", key.second, "\"} ", n, "\n");
    }
    absl::StrAppend(&out,
                    "# HELP roomwise_vda5050_publish_refused_total Messages of ours that failed "
                    "validation and were not sent.\n"
                    "# TYPE roomwise_vda5050_publish_refused_total counter\n");
    for (const auto& [topic, n] : refused_) {
        absl::StrAppend(&out, "roomwise_vda5050_publish_refused_total{topic=\"", topic, "\"} ", n,
                        "\n");
    }
    absl::StrAppend(&out,
                    "# HELP roomwise_vda5050_door_sensor_readings_total Door contact sensor "
                    "messages, by outcome.\n"
                    "# TYPE roomwise_vda5050_door_sensor_readings_total counter\n",
                    "roomwise_vda5050_door_sensor_readings_total{outcome=\"measured\"} ",
                    sensor_measured_, "\n",
                    "roomwise_vda5050_door_sensor_readings_total{outcome=\"repeated\"} ",
                    sensor_repeated_, "\n");
    for (const auto& [reason, n] : sensor_rejected_) {
        absl::StrAppend(
            &out, "roomwise_vda5050_door_sensor_readings_total{outcome=\"rejected\",reason=\"",
            reason, "\"} ", n, "\n");
    }
    return out;
}

}  // namespace roomwise::vda5050
