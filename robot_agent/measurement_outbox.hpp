#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <vector>

#include "robot_agent/door_sensing.hpp"

namespace roomwise::agent {

/// A measurement with its robot-unique id.
struct OutgoingMeasurement {
    uint64_t id = 0;
    DoorObservation observation;
};

/// Keeps every measurement until the server acknowledges its id, so neither a lost message nor
/// a reconnect loses one. Resends after `resend_after` (wall) or after mark_all_unsent().
class MeasurementOutbox {
public:
    using SteadyTime = std::chrono::steady_clock::time_point;

    /// `first_id`: ids count up from it (choose it unique per robot run, e.g. from wall time).
    MeasurementOutbox(uint64_t first_id, std::chrono::milliseconds resend_after,
                      std::size_t capacity = 100000)
        : next_id_(first_id), resend_after_(resend_after), capacity_(capacity) {}

    /// Store a measurement; returns its id. When full, the oldest is dropped.
    uint64_t add(const DoorObservation& observation);
    /// The measurements to send now (never sent, or sent longer than resend_after ago);
    /// marks them sent at `now`.
    [[nodiscard]] std::vector<OutgoingMeasurement> take_due(SteadyTime now);
    /// The server stored these; forget them. Unknown ids are ignored.
    void acknowledge(const std::vector<uint64_t>& ids);
    /// After a reconnect: everything pending goes out again at the next take_due().
    void mark_all_unsent();

    [[nodiscard]] std::size_t size() const { return pending_.size(); }
    [[nodiscard]] std::size_t dropped() const { return dropped_; }

private:
    struct Entry {
        OutgoingMeasurement measurement;
        bool sent = false;
        SteadyTime sent_at;
    };
    uint64_t next_id_;
    std::chrono::milliseconds resend_after_;
    std::size_t capacity_;
    std::size_t dropped_ = 0;
    std::map<uint64_t, Entry> pending_;
};

}  // namespace roomwise::agent
