#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "domain/building_map.hpp"
#include "domain/time.hpp"

namespace roomwise::sim {

/// Uniform random free points of the building, `clearance_m` away from walls, in rooms (a room
/// chosen uniformly, then a point in it) or in the corridor (outside every room). Only points a
/// robot can reach are sampled: connected to a charging station through cells at least
/// `pass_clearance_m` from walls (the robot's radius), so any building file works, also one with
/// free cells the robots cannot get to (a closed-off room, a map artefact). A building without
/// stations is not filtered.
class FreePointSampler {
public:
    static constexpr double kDefaultPassClearanceM = 0.25;

    FreePointSampler(const domain::BuildingMap& map, double clearance_m,
                     double pass_clearance_m = kDefaultPassClearanceM);

    /// A point in a room with probability `room_fraction`, else in the corridor (falls back to
    /// the other when one has no free cell). nullopt when the building has no free cell at all.
    [[nodiscard]] std::optional<domain::Point2> sample(std::mt19937_64& rng, double room_fraction) const;
    [[nodiscard]] std::size_t room_cell_count() const;
    [[nodiscard]] std::size_t corridor_cell_count() const { return corridor_.size(); }

private:
    [[nodiscard]] domain::Point2 jitter(domain::CellIndex c, std::mt19937_64& rng) const;
    const domain::BuildingMap& map_;
    double clearance_m_;
    std::vector<std::vector<domain::CellIndex>> rooms_;  // non-empty rooms only
    std::vector<domain::CellIndex> corridor_;
};

struct WorkloadConfig {
    double tasks_per_hour = 0.0;   ///< execute-task submissions per simulated hour (Poisson)
    double chain_fraction = 0.2;   ///< share of submissions that are chains (large tasks)
    int chain_min = 2;
    int chain_max = 4;
    double room_fraction = 0.7;
    double clearance_m = 0.5;
    uint64_t seed = 1;
    /// Arrivals are counted from here (e.g. the clock's epoch) instead of the first call, and
    /// ones already due are submitted at once (kMaxPerCall per call, the rest on the next ones,
    /// never dropped): runs with the same seed then submit the same tasks whatever their
    /// start-up delay or a slow server (the evaluation).
    std::optional<domain::Timestamp> start;
    /// Share of submissions (0..1) given a deadline `deadline_min` minutes after their arrival.
    /// Drawn from a stream of its own, so the tasks themselves (points, priorities, arrival
    /// times) are the same whatever the share; 0 (the default) draws nothing.
    double deadline_fraction = 0.0;
    double deadline_min = 30.0;  ///< minutes from arrival to deadline (> 0)
};

/// One submission: SubmitTask (one point) or SubmitChain (several), priority 2..4.
struct Submission {
    std::vector<domain::Point2> points;
    int priority = 2;
    std::optional<domain::Timestamp> deadline;  ///< SubmitTask/SubmitChain deadline; none: unset
};

/// Poisson arrivals of execute tasks in simulated time.
class WorkloadGenerator {
public:
    /// At most this many submissions per call of due().
    static constexpr std::size_t kMaxPerCall = 100;

    WorkloadGenerator(WorkloadConfig config, const domain::BuildingMap& map);
    /// The submissions that arrived up to `now`; the first call only starts the process.
    [[nodiscard]] std::vector<Submission> due(domain::Timestamp now);

private:
    [[nodiscard]] Submission make(domain::Timestamp arrival);
    WorkloadConfig config_;
    FreePointSampler sampler_;
    std::mt19937_64 rng_;
    std::mt19937_64 deadline_rng_;  ///< only for deadlines: the tasks stay the same
    std::optional<domain::Timestamp> next_;
};

}  // namespace roomwise::sim
