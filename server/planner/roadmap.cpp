#include "planner/roadmap.hpp"

#include <algorithm>
#include <limits>

namespace roomwise::planner {

int Roadmap::add_vertex(domain::Point2 p) {
    first_.clear();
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
    first_.clear();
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

void Roadmap::pack() {
    first_.assign(1, 0);
    to_.clear();
    length_.clear();
    for (const auto& edges : adj_) {
        for (const auto& e : edges) {
            to_.push_back(e.to);
            length_.push_back(e.length_m);
        }
        first_.push_back(to_.size());
    }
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

namespace {

/// The open set of shortest_paths: a 4-ary min-heap of vertices keyed by (distance, vertex),
/// each vertex at most once (its key lowered in place). It pops in exactly the order of a
/// binary heap of (distance, vertex) pairs with stale entries skipped (both pop the least
/// pair among the reached, unsettled vertices; keys are unique since a vertex is pushed only
/// on a strict improvement), so trees are the same, with a heap a few times smaller.
class OpenSet {
public:
    OpenSet(const std::vector<double>& dist, std::size_t n) : dist_(dist), pos_(n, -1) {
        heap_.reserve(n);
    }
    [[nodiscard]] bool empty() const { return heap_.empty(); }
    /// Adds `v` or moves it up after its distance fell.
    void push_or_lower(int v) {
        int i = pos_[static_cast<std::size_t>(v)];
        if (i < 0) {
            i = static_cast<int>(heap_.size());
            heap_.push_back(v);
        }
        up(i, v);
    }
    int pop() {
        const int top = heap_.front();
        pos_[static_cast<std::size_t>(top)] = -1;
        const int last = heap_.back();
        heap_.pop_back();
        if (!heap_.empty()) down(0, last);
        return top;
    }

private:
    [[nodiscard]] bool less(int a, int b) const {
        const double da = dist_[static_cast<std::size_t>(a)];
        const double db = dist_[static_cast<std::size_t>(b)];
        return da < db || (da == db && a < b);
    }
    void place(int i, int v) {
        heap_[static_cast<std::size_t>(i)] = v;
        pos_[static_cast<std::size_t>(v)] = i;
    }
    void up(int i, int v) {
        while (i > 0) {
            const int parent = (i - 1) / 4;
            const int pv = heap_[static_cast<std::size_t>(parent)];
            if (!less(v, pv)) break;
            place(i, pv);
            i = parent;
        }
        place(i, v);
    }
    void down(int i, int v) {
        const int n = static_cast<int>(heap_.size());
        for (;;) {
            const int first = 4 * i + 1;
            if (first >= n) break;
            int best = first;
            const int end = std::min(first + 4, n);
            for (int c = first + 1; c < end; ++c) {
                if (less(heap_[static_cast<std::size_t>(c)], heap_[static_cast<std::size_t>(best)])) best = c;
            }
            const int bv = heap_[static_cast<std::size_t>(best)];
            if (!less(bv, v)) break;
            place(i, bv);
            i = best;
        }
        place(i, v);
    }

    const std::vector<double>& dist_;
    std::vector<int> pos_;  ///< index in heap_, -1 when not in it
    std::vector<int> heap_;
};

}  // namespace

Roadmap::Tree Roadmap::shortest_paths(std::span<const Source> sources) const {
    Tree t;
    t.dist_m.assign(points_.size(), std::numeric_limits<double>::infinity());
    t.parent.assign(points_.size(), -1);
    t.settled.reserve(points_.size());
    OpenSet open(t.dist_m, points_.size());
    const bool packed = first_.size() == points_.size() + 1;
    for (const auto& s : sources) {
        if (s.cost_m < t.dist_m[static_cast<std::size_t>(s.vertex)]) {
            t.dist_m[static_cast<std::size_t>(s.vertex)] = s.cost_m;
            open.push_or_lower(s.vertex);
        }
    }
    while (!open.empty()) {
        const int v = open.pop();
        const double d = t.dist_m[static_cast<std::size_t>(v)];
        t.settled.push_back(v);
        const auto relax = [&](int to, double length_m) {
            const double nd = d + length_m;
            if (nd < t.dist_m[static_cast<std::size_t>(to)]) {
                t.dist_m[static_cast<std::size_t>(to)] = nd;
                t.parent[static_cast<std::size_t>(to)] = v;
                open.push_or_lower(to);
            }
        };
        if (packed) {
            const auto vi = static_cast<std::size_t>(v);
            for (std::size_t k = first_[vi]; k < first_[vi + 1]; ++k) relax(to_[k], length_[k]);
        } else {
            for (const auto& e : adj_[static_cast<std::size_t>(v)]) relax(e.to, e.length_m);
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
