#include "robot_agent/measurement_outbox.hpp"

namespace roomwise::agent {

uint64_t MeasurementOutbox::add(const DoorObservation& observation) {
    const uint64_t id = next_id_++;
    if (pending_.size() >= capacity_) {
        pending_.erase(pending_.begin());
        ++dropped_;
    }
    pending_.emplace(id, Entry{{id, observation}, false, {}});
    return id;
}

std::vector<OutgoingMeasurement> MeasurementOutbox::take_due(SteadyTime now) {
    std::vector<OutgoingMeasurement> out;
    for (auto& [id, e] : pending_) {
        if (!e.sent || now - e.sent_at >= resend_after_) {
            e.sent = true;
            e.sent_at = now;
            out.push_back(e.measurement);
        }
    }
    return out;
}

void MeasurementOutbox::acknowledge(const std::vector<uint64_t>& ids) {
    for (auto id : ids) pending_.erase(id);
}

void MeasurementOutbox::mark_all_unsent() {
    for (auto& [id, e] : pending_) e.sent = false;
}

}  // namespace roomwise::agent
