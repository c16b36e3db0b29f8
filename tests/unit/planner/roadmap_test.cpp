#include "planner/roadmap.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>

#include <gtest/gtest.h>

namespace roomwise::planner {
namespace {

TEST(Roadmap, MultiSourceDijkstra) {
    Roadmap g;
    const int a = g.add_vertex({0, 0});
    const int b = g.add_vertex({1, 0});
    const int c = g.add_vertex({1, 1});
    const int d = g.add_vertex({5, 5});  // isolated
    g.add_edge(a, b);
    g.add_edge(b, c);
    g.add_edge(b, a);  // duplicate ignored
    EXPECT_EQ(g.edge_count(), 2u);
    const Roadmap::Source src[] = {{a, 0.5}};
    const auto t = g.shortest_paths(src);
    EXPECT_DOUBLE_EQ(t.dist_m[static_cast<std::size_t>(c)], 2.5);
    EXPECT_TRUE(std::isinf(t.dist_m[static_cast<std::size_t>(d)]));
    EXPECT_EQ(g.path_to(t, c), (std::vector<int>{a, b, c}));
    EXPECT_EQ(g.nearest({0.9, 0.9}, 2), (std::vector<int>{c, b}));
}

/// The textbook search shortest_paths must equal: a binary heap of (distance, vertex) pairs,
/// stale entries skipped.
Roadmap::Tree reference_dijkstra(const Roadmap& g, std::span<const Roadmap::Source> sources) {
    Roadmap::Tree t;
    t.dist_m.assign(g.vertex_count(), std::numeric_limits<double>::infinity());
    t.parent.assign(g.vertex_count(), -1);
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
        for (const auto& e : g.edges(v)) {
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

TEST(Roadmap, DijkstraSettlesInTheOrderOfTheBinaryHeapSearchTiesIncluded) {
    // Grid-like graphs (many equal distances, so the tie order matters) and random ones, from
    // one and from several sources: the same distances bit for bit, parents and settling order.
    std::uint64_t lcg = 7;
    const auto next = [&lcg](std::uint64_t n) {
        lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
        return (lcg >> 33) % n;
    };
    for (int round = 0; round < 40; ++round) {
        Roadmap g;
        const bool grid = round % 2 == 0;
        const int n = 50 + static_cast<int>(next(300));
        for (int i = 0; i < n; ++i) {
            g.add_vertex(grid ? domain::Point2{static_cast<double>(i % 12), static_cast<double>(i / 12)}
                              : domain::Point2{0.01 * static_cast<double>(next(2000)),
                                               0.01 * static_cast<double>(next(2000))});
        }
        for (int k = 0; k < 6 * n; ++k) {
            const int a = static_cast<int>(next(static_cast<std::uint64_t>(n)));
            const int b = grid ? std::min(n - 1, a + (next(2) == 0 ? 1 : 12))
                               : static_cast<int>(next(static_cast<std::uint64_t>(n)));
            g.add_edge(a, b);
        }
        std::vector<Roadmap::Source> sources;
        const int count = 1 + static_cast<int>(next(4));
        for (int k = 0; k < count; ++k) {
            sources.push_back({static_cast<int>(next(static_cast<std::uint64_t>(n))),
                               grid ? static_cast<double>(next(3)) : 0.001 * static_cast<double>(next(1000))});
        }
        const auto want = reference_dijkstra(g, sources);
        for (const bool packed : {false, true}) {  // the edge lists, then the packed arrays
            if (packed) g.pack();
            const auto got = g.shortest_paths(sources);
            ASSERT_EQ(got.settled, want.settled) << "round " << round << " packed " << packed;
            ASSERT_EQ(got.parent, want.parent) << "round " << round << " packed " << packed;
            for (std::size_t v = 0; v < want.dist_m.size(); ++v) {
                ASSERT_EQ(std::bit_cast<std::uint64_t>(got.dist_m[v]),
                          std::bit_cast<std::uint64_t>(want.dist_m[v]))
                    << "round " << round << " vertex " << v << " packed " << packed;
            }
        }
        // An edge added after pack() is searched too.
        const int extra = g.add_vertex({-50.0, -50.0});
        g.add_edge(sources.front().vertex, extra);
        EXPECT_FALSE(std::isinf(g.shortest_paths(sources).dist_m[static_cast<std::size_t>(extra)]));
        EXPECT_GT(want.settled.size(), 10U);
    }
}

TEST(Roadmap, ComponentsFollowTheEdges) {
    Roadmap g;
    const int a = g.add_vertex({0, 0});
    const int b = g.add_vertex({1, 0});
    const int c = g.add_vertex({2, 0});
    const int d = g.add_vertex({3, 0});
    g.add_edge(a, b);
    g.add_edge(c, d);
    EXPECT_EQ(g.component(a), g.component(b));
    EXPECT_EQ(g.component(c), g.component(d));
    EXPECT_NE(g.component(a), g.component(c));
    g.add_edge(b, c);  // joins the two
    EXPECT_EQ(g.component(a), g.component(d));
}

}  // namespace
}  // namespace roomwise::planner
