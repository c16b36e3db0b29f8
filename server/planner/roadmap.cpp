#include "planner/roadmap.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

namespace roomwise::planner {

int Roadmap::add_vertex(domain::Point2 p) {
    points_.push_back(p);
    adj_.emplace_back();
    uf_parent_.push_back(static_cast<int>(points_.size() - 1));
    uf_size_.push_back(1);
    return static_cast<int>(points_.size() - 1);
}

int Roadmap::component(int v) const {
    while (uf_parent_[static_cast<std::size_t>(v)] != v) v = uf_parent_[static_cast<std::size_t>(v)];
    return v;
}

bool Roadmap::has_edge(int a, int b) const {
    const auto& e = adj_[static_cast<std::size_t>(a)];
    return std::any_of(e.begin(), e.end(), [b](const Edge& x) { return x.to == b; });
}

void Roadmap::add_edge(int a, int b) {
    if (a == b || has_edge(a, b)) return;
    const double len = domain::distance_m(point(a), point(b));
    adj_[static_cast<std::size_t>(a)].push_back({b, len});
    adj_[static_cast<std::size_t>(b)].push_back({a, len});
    ++edge_count_;
    int ra = component(a), rb = component(b);
    if (ra == rb) return;
    if (uf_size_[static_cast<std::size_t>(ra)] < uf_size_[static_cast<std::size_t>(rb)]) std::swap(ra, rb);
    uf_parent_[static_cast<std::size_t>(rb)] = ra;
    uf_size_[static_cast<std::size_t>(ra)] += uf_size_[static_cast<std::size_t>(rb)];
}

std::vector<int> Roadmap::nearest(domain::Point2 p, std::size_t k) const {
    // A linear scan: the roadmap has ~10^3 vertices and attachments are cached, so a spatial
    // index would not pay for itself.
    std::vector<std::pair<double, int>> d;
    d.reserve(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const double dx = points_[i].x_m - p.x_m;
        const double dy = points_[i].y_m - p.y_m;
        d.emplace_back(dx * dx + dy * dy, static_cast<int>(i));
    }
    k = std::min(k, d.size());
    std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
    std::vector<int> out;
    out.reserve(k);
    for (std::size_t i = 0; i < k; ++i) out.push_back(d[i].second);
    return out;
}

Roadmap::Tree Roadmap::shortest_paths(std::span<const Source> sources) const {
    Tree t;
    t.dist_m.assign(points_.size(), std::numeric_limits<double>::infinity());
    t.parent.assign(points_.size(), -1);
    t.settled.reserve(points_.size());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (const auto& s : sources) {
        if (s.cost_m < t.dist_m[static_cast<std::size_t>(s.vertex)]) {
            t.dist_m[static_cast<std::size_t>(s.vertex)] = s.cost_m;
            open.emplace(s.cost_m, s.vertex);
        }
    }
    while (!open.empty()) {
        const auto [d, v] = open.top();
        open.pop();
        if (d > t.dist_m[static_cast<std::size_t>(v)]) continue;
        t.settled.push_back(v);
        for (const auto& e : adj_[static_cast<std::size_t>(v)]) {
            const double nd = d + e.length_m;
            if (nd < t.dist_m[static_cast<std::size_t>(e.to)]) {
                t.dist_m[static_cast<std::size_t>(e.to)] = nd;
                t.parent[static_cast<std::size_t>(e.to)] = v;
                open.emplace(nd, e.to);
            }
        }
    }
    return t;
}

std::vector<int> Roadmap::path_to(const Tree& tree, int v) const {
    std::vector<int> out;
    for (int u = v; u >= 0; u = tree.parent[static_cast<std::size_t>(u)]) out.push_back(u);
    std::reverse(out.begin(), out.end());
    return out;
}

}  // namespace roomwise::planner
