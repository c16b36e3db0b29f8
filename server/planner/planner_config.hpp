#pragma once

#include <cstddef>

#include "planner/battery_model.hpp"

namespace roomwise::planner {

/// How the roadmap is built and how points are attached to it (docs/planner.md).
struct RoadmapConfig {
    unsigned samples = 1200;            ///< PRM* milestones sampled in the free space
    unsigned attach_neighbours = 12;    ///< nearest roadmap vertices tried when attaching a point
    double door_portal_depth_m = 0.6;   ///< portal vertex this far inside a room behind its door
    std::size_t max_cached_points = 50'000;  ///< attachment cache bound (cleared when full)
    std::size_t max_cached_pairs = 50'000;   ///< estimate(a, b) cache bound (cleared when full)
    /// Shortest-path trees kept, least recently used first out: one per start pose, so a
    /// fleet's idle robots asking again from where they stand reuse theirs (~20 KB each with
    /// the default samples).
    std::size_t max_cached_searches = 256;
    /// Target costs kept per cached tree (exact and coarse each; cleared when full), so a
    /// batch asked again from the same start is answered without routing. 0 (the default)
    /// keeps none: in a server every request comes from a new pose, so the memo would cost a
    /// hash insert per target and up to ~140 KB per cached tree at 1,000 pending for little
    /// reuse. The what-if engine, where idle robots ask again from where they stand, sets it.
    std::size_t max_costs_per_search = 0;
    /// Line of sight between roadmap vertices is remembered per ordered pair (VertexSight, two
    /// bits each: ~0.4 MB with the default samples, 4 MB at 4,096 vertices) up to this many
    /// vertices; above it every check walks the grid. The answers are the same either way.
    std::size_t max_sight_vertices = 4096;
};

/// Immutable planner configuration, given once to the constructor.
struct PlannerConfig {
    double robot_radius_m = 0.25;    ///< footprint radius; the grid is inflated by it
    double speed_mps = 0.5;          ///< for TravelCost::duration_s
    double turn_rate_radps = 1.0;    ///< for TravelCost::duration_s
    BatteryWeights battery{0.05, 0.02};
    /// Seeds the roadmap's sampler (per planner) and, on the first planner of the process,
    /// ompl::RNG::setSeed (see ensure_ompl_initialised in docs/planner.md).
    unsigned seed = 42;
    /// A start closer than this to a free cell is snapped onto it (robots brush walls).
    double start_snap_m = 0.3;
    /// Time budget of the RRTConnect fallback in plan() when the roadmap has no path, seconds.
    double fallback_time_s = 0.5;
    RoadmapConfig roadmap;
};

}  // namespace roomwise::planner
