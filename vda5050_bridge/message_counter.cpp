#include "vda5050_bridge/message_counter.hpp"

#include <vector>

#include "prometheus/metric_family.h"
#include "prometheus/text_serializer.h"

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
    using prometheus::ClientMetric;
    using prometheus::MetricFamily;
    const auto sample = [](std::vector<ClientMetric::Label> labels, uint64_t n) {
        ClientMetric m;
        m.label = std::move(labels);
        m.counter.value = static_cast<double>(n);
        return m;
    };
    const auto family = [](std::string name, std::string help) {
        return MetricFamily{std::move(name), std::move(help), prometheus::MetricType::Counter, {}};
    };
    std::lock_guard lock(mu_);
    std::vector<MetricFamily> families;
    auto& accepted = families.emplace_back(
        family("roomwise_vda5050_messages_accepted_total",
               "VDA 5050 messages received that passed validation."));
    for (const auto& [topic, n] : accepted_) accepted.metric.push_back(sample({{"topic", topic}}, n));
    auto& rejected = families.emplace_back(
        family("roomwise_vda5050_messages_rejected_total",
               "VDA 5050 messages received and rejected, by reason."));
    for (const auto& [key, n] : rejected_) {
        rejected.metric.push_back(sample({{"topic", key.first}, {"reason", key.second}}, n));
    }
    auto& refused = families.emplace_back(
        family("roomwise_vda5050_publish_refused_total",
               "Messages of ours that failed validation and were not sent."));
    for (const auto& [topic, n] : refused_) refused.metric.push_back(sample({{"topic", topic}}, n));
    auto& sensor = families.emplace_back(family("roomwise_vda5050_door_sensor_readings_total",
                                                "Door contact sensor messages, by outcome."));
    sensor.metric.push_back(sample({{"outcome", "measured"}}, sensor_measured_));
    sensor.metric.push_back(sample({{"outcome", "repeated"}}, sensor_repeated_));
    for (const auto& [reason, n] : sensor_rejected_) {
        sensor.metric.push_back(sample({{"outcome", "rejected"}, {"reason", reason}}, n));
    }
    return prometheus::TextSerializer{}.Serialize(families);
}

}  // namespace roomwise::vda5050
