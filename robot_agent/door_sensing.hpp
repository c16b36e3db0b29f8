#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "domain/geometry.hpp"
#include "domain/time.hpp"

namespace roomwise::agent {

/// One door of the simulator's broadcast (thesis table 4.1).
struct DoorReading {
    int door_id = 0;
    domain::Point2 position;
    bool open = false;
    domain::Timestamp timestamp;
};

/// A measurement to forward (thesis table 4.4), before it gets an id.
struct DoorObservation {
    int door_id = 0;
    domain::Timestamp measured_at;
    bool open = false;
};

struct DoorSensingConfig {
    double range_m = 1.5;
    /// While the robot stays in range: measure again after this long (simulated).
    domain::Seconds remeasure_after{60.0};
};

/// Turns the door broadcast into measurements the way a robot's sensor would see them: a door
/// is measured when the robot comes within range, again when its state changes while in range,
/// and again every remeasure_after while the robot stays; never twice per broadcast otherwise.
class DoorSensing {
public:
    explicit DoorSensing(DoorSensingConfig config) : config_(config) {}

    /// Observe at `robot` and `now` with the latest broadcast `doors` (by door id).
    [[nodiscard]] std::vector<DoorObservation> observe(domain::Point2 robot, domain::Timestamp now,
                                                       const std::map<int, DoorReading>& doors);

    /// The same observations, for a caller that numbers its broadcasts: `generation` changes
    /// whenever `doors` does. While it stays the same and the robot stays within
    /// kNearSlackM of where all doors were last checked, only the doors that were near then
    /// are checked (a door farther than range + slack cannot have come into range, and its
    /// track already says out of range), so a robot's sensing costs a few doors per step.
    [[nodiscard]] std::vector<DoorObservation> observe(domain::Point2 robot, domain::Timestamp now,
                                                       const std::map<int, DoorReading>& doors,
                                                       std::uint64_t generation);

    /// How far the robot may move before observe(..., generation) checks every door again.
    static constexpr double kNearSlackM = 2.0;

    [[nodiscard]] const DoorSensingConfig& config() const { return config_; }

private:
    struct Track {
        bool in_range = false;
        bool last_open = false;
        domain::Timestamp last_measured;
    };
    /// A door within range + slack of the last full check, with its reading then (its track
    /// is looked up by id, so a copied DoorSensing never points into another's tracks).
    struct Near {
        int door_id = 0;
        domain::Point2 position;
        bool open = false;
    };
    /// One door's rule (entered, changed while in range, stale): appends its measurement.
    void check(int id, domain::Point2 position, bool open, Track& track, domain::Point2 robot,
               domain::Timestamp now, std::vector<DoorObservation>& out) const;
    /// Every door, as observe(); when `near` is given, fills it with the doors near `robot`.
    std::vector<DoorObservation> check_all(domain::Point2 robot, domain::Timestamp now,
                                           const std::map<int, DoorReading>& doors,
                                           std::vector<Near>* near);

    DoorSensingConfig config_;
    std::map<int, Track> tracks_;
    // observe(..., generation)'s memory of its last full check.
    bool near_valid_ = false;
    std::uint64_t near_generation_ = 0;
    domain::Point2 near_at_;
    std::vector<Near> near_;
};

}  // namespace roomwise::agent
