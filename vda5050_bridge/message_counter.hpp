#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "vda5050_bridge/message_decoder.hpp"

namespace roomwise::vda5050 {

/// Counts rejected and accepted messages per topic (and reason), for /metrics. Thread-safe.
class MessageCounter {
public:
    void accepted(Topic topic);
    void rejected(Topic topic, RejectReason reason);
    /// A door contact sensor reading: turned into a measurement, dropped as a repeat, rejected.
    void sensor_reading(bool measured);
    void sensor_rejected(RejectReason reason);
    /// A message published by us that failed our own validation (a bug; it is not sent).
    void refused_to_publish(Topic topic);

    [[nodiscard]] uint64_t rejected_total() const;
    [[nodiscard]] uint64_t accepted_count(Topic topic) const;
    /// Prometheus text exposition of the counters (`roomwise_vda5050_messages_*`).
    [[nodiscard]] std::string exposition() const;

private:
    mutable std::mutex mu_;
    std::map<std::string, uint64_t> accepted_;
    std::map<std::pair<std::string, std::string>, uint64_t> rejected_;
    std::map<std::string, uint64_t> refused_;
    uint64_t sensor_measured_ = 0;
    uint64_t sensor_repeated_ = 0;
    std::map<std::string, uint64_t> sensor_rejected_;
};

}  // namespace roomwise::vda5050
