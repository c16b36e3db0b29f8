#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "planner/roadmap.hpp"
#include "world/collision_grid.hpp"

namespace roomwise::planner {

/// Line of sight between ordered pairs of roadmap vertices (`grid.segment_free(point(a),
/// point(b))`), each pair checked once and remembered: the same answer as the check, without
/// its grid traversal when asked again. The planner's string pulling asks the same few
/// thousand vertex pairs from every start (the what-if engine's day asks ~250,000 times for
/// ~8,000 pairs). The roadmap and the grid must not change while it is used (the Planner's
/// never do). Two bits per ordered pair, filled lazily with relaxed atomics: every thread
/// computes the same value for a pair, so it is safe to share between request threads.
/// A roadmap with more than `max_vertices` vertices gets no table (every query is checked).
class VertexSight final {
public:
    VertexSight(const world::CollisionGrid& grid, const Roadmap& roadmap,
                std::size_t max_vertices);

    /// Whether the segment from vertex `a` to vertex `b` is free.
    [[nodiscard]] bool free(int a, int b) const;
    /// Whether answers are remembered (the roadmap is within max_vertices).
    [[nodiscard]] bool enabled() const { return words_ != nullptr; }

private:
    const world::CollisionGrid* grid_;
    const Roadmap* roadmap_;
    std::size_t n_ = 0;
    /// Pair (a, b) is bits 2k, 2k+1 of word k / 16 with k = a * n + b: 0 unknown, 1 free,
    /// 2 blocked.
    std::unique_ptr<std::atomic<std::uint32_t>[]> words_;
};

}  // namespace roomwise::planner
