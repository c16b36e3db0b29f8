#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace roomwise::allocator {

/// The expected policy's fleet-level assignment (docs/cost-model.md, "Fleet-level
/// assignment"): the requesting robot's best few chains are assigned, at least total expected
/// cost, among it and the other robots that are idle or will soon be free, and the requester
/// takes the chain it gets, so that it does not take a chain another robot would reach while
/// its door is open. Off by default (AllocatorConfig::expected.fleet).
struct FleetAssignmentConfig {
    bool enabled = false;
    /// K: the requester's best chains (offered now, reserve checked) that are assigned (>= 1).
    std::size_t max_chains = 8;
    /// M: at most this many other robots, the soonest free first.
    std::size_t max_robots = 7;
    /// Other robots free later than this after now are left out (s, >= 0).
    double horizon_s = 900.0;
    /// The requester gives up its own best chain only when the assignment saves at least this
    /// many robot seconds over the best assignment in which it keeps it (>= 0): the other
    /// robots' availability is a forecast.
    double min_gain_s = 30.0;
};

/// What the assignment gives the requester and the others.
struct FleetChoice {
    /// The requester's chain: an index into its costs (0, its own best, unless the assignment
    /// saves at least min_gain_s by another).
    std::size_t chain = 0;
    /// Each other robot's chain in the same assignment, or nullopt (none of these).
    std::vector<std::optional<std::size_t>> others;
    /// Robot seconds the chosen assignment saves over the best one keeping chain 0 (0 when it
    /// keeps it).
    double gain_s = 0.0;
};

/// Solves the assignment. `requester[k]`: the requester's cost of chain k, best first
/// (non-empty); `others[r][k]`: robot r's cost of chain k, nullopt if it cannot take it (each
/// row as long as `requester`). Costs are expected robot seconds as ranked (the rank already
/// subtracts what passing a chain over costs, so a chain left unassigned costs 0). The
/// requester always gets a chain; another robot may get none (it does other work).
[[nodiscard]] FleetChoice choose_for_requester(
    std::span<const double> requester,
    std::span<const std::vector<std::optional<double>>> others, double min_gain_s);

}  // namespace roomwise::allocator
