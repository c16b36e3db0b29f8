#include "planner/vertex_sight.hpp"

#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace roomwise::planner {
namespace {

// A 6 x 4 m room with a wall across most of its middle (a gap at the top), and vertices
// scattered over it, some inside the wall.
struct Scene {
    world::CollisionGrid grid;
    Roadmap roadmap;
};

Scene scene(int vertices) {
    const int w = 60;
    const int h = 40;
    std::vector<domain::CellState> cells(static_cast<std::size_t>(w * h), domain::CellState::kFree);
    for (int y = 0; y < 30; ++y) cells[static_cast<std::size_t>(y * w + 30)] = domain::CellState::kOccupied;
    Scene s;
    s.grid = world::CollisionGrid::inflate(domain::OccupancyGrid(w, h, 0.1, {0.0, 0.0}, cells), 0.15);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ux(0.0, 6.0);
    std::uniform_real_distribution<double> uy(0.0, 4.0);
    for (int i = 0; i < vertices; ++i) s.roadmap.add_vertex({ux(rng), uy(rng)});
    return s;
}

TEST(VertexSight, RemembersExactlyWhatTheGridSaysForEveryOrderedPair) {
    // Every ordered pair, asked twice (the second time from the table), and with the table
    // switched off: always the grid's own answer. Both answers must occur, or the test
    // would not see a wrongly packed bit.
    const auto s = scene(70);
    const VertexSight table(s.grid, s.roadmap, 4096);
    const VertexSight none(s.grid, s.roadmap, 0);
    ASSERT_TRUE(table.enabled());
    ASSERT_FALSE(none.enabled());
    int free = 0;
    int blocked = 0;
    for (int round = 0; round < 2; ++round) {
        for (int a = 0; a < 70; ++a) {
            for (int b = 0; b < 70; ++b) {
                const bool want = s.grid.segment_free(s.roadmap.point(a), s.roadmap.point(b));
                ASSERT_EQ(table.free(a, b), want) << "round " << round << " " << a << " -> " << b;
                ASSERT_EQ(none.free(a, b), want) << a << " -> " << b;
                (want ? free : blocked) += 1;
            }
        }
    }
    EXPECT_GT(free, 500);
    EXPECT_GT(blocked, 500);
}

TEST(VertexSight, AsymmetricAnswersAreKeptPerDirection) {
    // Only (a, b) is asked: (b, a) must still come from the grid, not from a's answer.
    const auto s = scene(40);
    const VertexSight table(s.grid, s.roadmap, 4096);
    for (int a = 0; a < 40; ++a) {
        for (int b = a + 1; b < 40; ++b) (void)table.free(a, b);
    }
    for (int a = 0; a < 40; ++a) {
        for (int b = 0; b < 40; ++b) {
            ASSERT_EQ(table.free(b, a), s.grid.segment_free(s.roadmap.point(b), s.roadmap.point(a)));
        }
    }
}

TEST(VertexSight, TooLargeARoadmapGetsNoTable) {
    const auto s = scene(20);
    EXPECT_FALSE(VertexSight(s.grid, s.roadmap, 19).enabled());
    EXPECT_TRUE(VertexSight(s.grid, s.roadmap, 20).enabled());
}

}  // namespace
}  // namespace roomwise::planner
