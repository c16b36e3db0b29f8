#include "planner/vertex_sight.hpp"

namespace roomwise::planner {

VertexSight::VertexSight(const world::CollisionGrid& grid, const Roadmap& roadmap,
                         std::size_t max_vertices)
    : grid_(&grid), roadmap_(&roadmap), n_(roadmap.vertex_count()) {
    if (n_ == 0 || n_ > max_vertices) return;
    const std::size_t words = (n_ * n_ + 15) / 16;
    words_ = std::make_unique<std::atomic<std::uint32_t>[]>(words);
    for (std::size_t i = 0; i < words; ++i) words_[i].store(0, std::memory_order_relaxed);
}

bool VertexSight::free(int a, int b) const {
    if (!words_) return grid_->segment_free(roadmap_->point(a), roadmap_->point(b));
    const std::size_t k = static_cast<std::size_t>(a) * n_ + static_cast<std::size_t>(b);
    auto& word = words_[k / 16];
    const unsigned shift = static_cast<unsigned>(k % 16) * 2;
    const std::uint32_t known = (word.load(std::memory_order_relaxed) >> shift) & 3U;
    if (known != 0) return known == 1;
    const bool f = grid_->segment_free(roadmap_->point(a), roadmap_->point(b));
    word.fetch_or((f ? 1U : 2U) << shift, std::memory_order_relaxed);
    return f;
}

}  // namespace roomwise::planner
