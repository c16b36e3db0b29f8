#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "allocator/decision.hpp"
#include "domain/building.hpp"
#include "domain/fleet_state.hpp"
#include "domain/geometry.hpp"
#include "domain/open_possibility.hpp"
#include "domain/time.hpp"
#include "domain/travel_cost_estimator.hpp"
#include "domain/weights.hpp"

namespace roomwise::allocator {

struct AllocatorConfig;
struct AllocateOptions;

/// What every task kind sees of one decision (Allocator::decide builds it once per call):
/// the inputs, the allocator's parts and the two questions all kinds ask, the open possibility
/// at an arrival time and the battery left at the nearest station after a trip.
struct DecisionContext {
    domain::Timestamp now;
    const domain::TaskRequest& request;
    const domain::AllocationSnapshot& snapshot;
    const domain::CostModel& model;
    const AllocateOptions& options;
    const AllocatorConfig& config;
    const domain::Building& building;
    const domain::TravelCostEstimator& estimator;
    const domain::OpenPossibilityLookup& lookup;
    std::span<const domain::Point2> stations;  ///< snapshot.stations' positions, same order
    domain::Point2 here;                       ///< the robot
    double battery_pct = 0.0;                  ///< the robot's battery, percent
    std::size_t wanted = 1;                    ///< offers to find: 1 + max_alternatives

    /// The lookup's possibility for `door` reached `eta_s` seconds after `now`, over the
    /// arrival window of the config.
    [[nodiscard]] double arrival_possibility(domain::DoorId door, double eta_s) const;

    /// Half the arrival window of a door reached `eta_s` seconds from now (AllocatorConfig).
    [[nodiscard]] domain::Duration arrival_half_width(double eta_s) const;

    /// Battery (percent) left after a trip of `trip_pct` ending at `last` and the way from
    /// there to the nearest reachable station; nullopt when no station is reachable from
    /// `last`. Without any station there is nothing to keep a reserve for: battery - trip.
    [[nodiscard]] std::optional<double> reserve_after(domain::Point2 last, double trip_pct,
                                                      DecisionStats& stats) const;
};

}  // namespace roomwise::allocator
