#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "domain/geometry.hpp"
#include "domain/travel_cost_estimator.hpp"
#include "planner/planner_config.hpp"
#include "services/ports/path_planner.hpp"
#include "world/collision_grid.hpp"
#include "world/world.hpp"

namespace roomwise::planner {

/// Roadmap figures, for logs and the benchmark.
struct RoadmapStats {
    std::size_t vertices = 0;
    std::size_t edges = 0;
    std::size_t static_targets = 0;  ///< doors, door portals and stations attached as vertices
    std::chrono::duration<double> build_time{0.0};
};

/// Path planning on one building. Built once per map: inflates the grid by the robot radius and
/// builds a PRM* roadmap with OMPL (doors, their room-side portals and stations attached as
/// vertices). Cost estimates are one Dijkstra over the roadmap per start; full trajectories are
/// planned with OMPL only for goals actually handed out. All const members are safe to call
/// concurrently. Design and figures: docs/planner.md.
class Planner final : public domain::TravelCostEstimator, public services::PathPlanner {
public:
    /// Builds the roadmap (tens of milliseconds on the default office). The world is copied.
    Planner(const world::World& world, PlannerConfig config);
    ~Planner() override;
    Planner(const Planner&) = delete;
    Planner& operator=(const Planner&) = delete;
    Planner(Planner&&) noexcept;
    Planner& operator=(Planner&&) noexcept;

    /// Costs from `from` to every target along the roadmap (string-pulled), one search for all.
    /// nullopt for a target that is not free in the inflated grid or not connected to `from`.
    [[nodiscard]] std::vector<std::optional<domain::TravelCost>> estimate_many(
        domain::Point2 from, std::span<const domain::Point2> targets) const override;

    /// As estimate_many, costing each target's string-pulled roadmap route without tightening
    /// its corners: about 4x faster, never shorter than estimate_many's route (docs/planner.md
    /// has the measured difference). Shares the search with a following estimate_many from the
    /// same point.
    [[nodiscard]] std::vector<std::optional<domain::TravelCost>> estimate_many_coarse(
        domain::Point2 from, std::span<const domain::Point2> targets) const override;

    /// One trip's cost; cached per (from, to) pair since chains ask the same legs repeatedly.
    [[nodiscard]] std::optional<domain::TravelCost> estimate(domain::Point2 from,
                                                             domain::Point2 to) const override;

    /// A collision-free trajectory from `from` to `to`: the roadmap path shortened with OMPL's
    /// PathSimplifier (RRTConnect when the roadmap has none). Each waypoint holds the heading of
    /// the segment arriving at it; the first the start yaw when given. INVALID_ARGUMENT for a
    /// start or goal that is off the map or not free for the robot, NOT_FOUND when no path exists.
    [[nodiscard]] absl::StatusOr<domain::Trajectory> plan(
        domain::Point2 from, domain::Point2 to, std::optional<double> start_yaw_rad = {}) const;

    /// plan() leg by leg from `from` through `goals`; each leg starts with the previous heading.
    [[nodiscard]] absl::StatusOr<std::vector<domain::Trajectory>> plan_chain(
        domain::Pose2 from, std::span<const domain::Point2> goals) const override;

    /// The naive planner without the roadmap: OMPL RRTConnect (time budget `time_s`) and
    /// PathSimplifier::simplifyMax. The benchmark's baseline and the tests' reference.
    [[nodiscard]] absl::StatusOr<domain::Trajectory> plan_without_roadmap(domain::Point2 from,
                                                                          domain::Point2 to,
                                                                          double time_s) const;

    /// OK when a robot at `from` can reach `to`; INVALID_ARGUMENT / NOT_FOUND naming the point.
    [[nodiscard]] absl::Status check_reachable(domain::Point2 from,
                                               domain::Point2 to) const override;

    /// The inflated grid the planner checks against.
    [[nodiscard]] const world::CollisionGrid& collision_grid() const;
    [[nodiscard]] const PlannerConfig& config() const;
    [[nodiscard]] RoadmapStats roadmap_stats() const;

    /// Cost of a trajectory with this planner's weights, speed and turn rate.
    [[nodiscard]] domain::TravelCost cost_of(const domain::Trajectory& t) const;

private:
    class Impl;
    std::unique_ptr<Impl> impl_;
};

/// Calls ompl::RNG::setSeed(seed) and quiets OMPL logging to warnings, once per process: OMPL
/// accepts a seed only before its first RNG exists, so later calls (other seeds included) are
/// no-ops. Planner calls it; call it earlier yourself to pin the process seed. Returns the seed
/// in effect.
unsigned ensure_ompl_initialised(unsigned seed);

}  // namespace roomwise::planner
