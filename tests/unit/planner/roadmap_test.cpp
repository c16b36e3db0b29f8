#include "planner/roadmap.hpp"

#include <cmath>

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
