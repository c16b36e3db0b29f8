// Roadmap cost estimates vs the naive baseline (OMPL RRTConnect + simplify per candidate), in
// one run on the same seeded poses and candidates. Usage: roomwise_bench_planner [building.yaml]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "planner/planner.hpp"
#include "world/world.hpp"

namespace {

using roomwise::domain::Point2;
using Clock = std::chrono::steady_clock;

constexpr int kRequests = 50;
constexpr int kCandidates = 1000;
constexpr int kBaselinePairs = 100;
constexpr double kBaselineBudgetS = 1.0;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
    return v[std::min(i, v.size() - 1)];
}

}  // namespace

int main(int argc, char** argv) {
    const char* path = argc > 1 ? argv[1] : ROOMWISE_OFFICE_BUILDING;
    auto world = roomwise::world::load_world(path);
    if (!world.ok()) {
        std::fprintf(stderr, "%s\n", std::string(world.status().message()).c_str());
        return 1;
    }
    const roomwise::planner::PlannerConfig config;
    const auto t_build = Clock::now();
    const roomwise::planner::Planner planner(*world, config);
    const double build_ms = ms_since(t_build);
    const auto stats = planner.roadmap_stats();

    // Seeded random free poses and candidates over the whole map (rooms and corridor).
    std::mt19937 rng(7);
    const auto lo = world->grid.origin();
    const auto hi = world->grid.max_corner();
    std::uniform_real_distribution<double> ux(lo.x_m, hi.x_m);
    std::uniform_real_distribution<double> uy(lo.y_m, hi.y_m);
    const auto random_free = [&] {
        for (;;) {
            const Point2 p{ux(rng), uy(rng)};
            if (planner.collision_grid().is_free(p)) return p;
        }
    };
    std::vector<Point2> starts(kRequests);
    for (auto& s : starts) s = random_free();
    std::vector<Point2> candidates(kCandidates);
    for (auto& c : candidates) c = random_free();

    // Roadmap: the first request attaches the candidates (cold); the rest hit the cache.
    std::vector<std::vector<std::optional<roomwise::domain::TravelCost>>> est(kRequests);
    std::vector<double> request_ms;
    double cold_ms = 0.0;
    for (int r = 0; r < kRequests; ++r) {
        const auto t0 = Clock::now();
        est[static_cast<std::size_t>(r)] = planner.estimate_many(starts[static_cast<std::size_t>(r)], candidates);
        const double ms = ms_since(t0);
        if (r == 0) {
            cold_ms = ms;
        } else {
            request_ms.push_back(ms);
        }
    }
    int unreachable = 0;
    for (const auto& e : est) unreachable += static_cast<int>(std::count(e.begin(), e.end(), std::nullopt));

    // Naive baseline on a subset of (request, candidate) pairs, spread over both.
    double baseline_ms = 0.0;
    double diff_sum = 0.0;
    double diff_max = -1e9;
    int compared = 0;
    int baseline_failed = 0;
    for (int i = 0; i < kBaselinePairs; ++i) {
        const auto r = static_cast<std::size_t>(i % kRequests);
        const auto c = static_cast<std::size_t>((i * 37) % kCandidates);
        const auto t0 = Clock::now();
        const auto traj = planner.plan_without_roadmap(starts[r], candidates[c], kBaselineBudgetS);
        baseline_ms += ms_since(t0);
        if (!traj.ok()) {
            ++baseline_failed;
            continue;
        }
        if (!est[r][c]) continue;
        const double base = roomwise::planner::path_length_m(*traj);
        if (base < 1e-6) continue;
        const double d = 100.0 * (est[r][c]->length_m - base) / base;
        diff_sum += d;
        diff_max = std::max(diff_max, d);
        ++compared;
    }
    const double baseline_per_1000_ms = baseline_ms / kBaselinePairs * kCandidates;

    // Full trajectories for handed-out goals.
    std::vector<double> plan_ms;
    for (int i = 0; i < 50; ++i) {
        const auto t0 = Clock::now();
        const auto t = planner.plan(starts[static_cast<std::size_t>(i)], candidates[static_cast<std::size_t>(i * 19 % kCandidates)]);
        plan_ms.push_back(ms_since(t0));
        (void)t;
    }

    const double p50 = percentile(request_ms, 0.5);
    const double p99 = percentile(request_ms, 0.99);
    std::printf("Planner benchmark: %s\n", path);
    std::printf("map %dx%d cells at %.2f m, robot radius %.2f m, seed %u\n", world->grid.width(),
                world->grid.height(), world->grid.resolution_m(), config.robot_radius_m, config.seed);
    std::printf("%-58s %12s\n", "metric", "value");
    std::printf("%-58s %12.1f\n", "roadmap build time (ms, incl. grid inflation)", build_ms);
    std::printf("%-58s %12zu\n", "roadmap vertices", stats.vertices);
    std::printf("%-58s %12zu\n", "roadmap edges", stats.edges);
    std::printf("%-58s %12.2f\n", "roadmap: 1000 candidates, first request (attach, ms)", cold_ms);
    std::printf("%-58s %12.2f\n", "roadmap: 1000 candidates per request p50 (ms)", p50);
    std::printf("%-58s %12.2f\n", "roadmap: 1000 candidates per request p99 (ms)", p99);
    std::printf("%-58s %12d\n", "roadmap: unreachable answers (of 50000)", unreachable);
    std::printf("%-58s %12.1f\n", "naive RRTConnect+simplify, per candidate (ms)", baseline_ms / kBaselinePairs);
    std::printf("%-58s %12.0f\n", "naive per 1000 candidates (ms, measured on 100, x10)", baseline_per_1000_ms);
    std::printf("%-58s %12d\n", "naive: failed within 1 s budget (of 100)", baseline_failed);
    std::printf("%-58s %12.0fx\n", "speed-up naive / roadmap p50", baseline_per_1000_ms / p50);
    std::printf("%-58s %12.2f\n", "path length roadmap vs naive, mean difference (%)", compared > 0 ? diff_sum / compared : 0.0);
    std::printf("%-58s %12.2f\n", "path length roadmap vs naive, max difference (%)", diff_max);
    std::printf("%-58s %12d\n", "pairs compared", compared);
    std::printf("%-58s %12.2f\n", "plan() full trajectory p50 (ms)", percentile(plan_ms, 0.5));
    std::printf("%-58s %12.2f\n", "plan() full trajectory p99 (ms)", percentile(plan_ms, 0.99));
    return 0;
}
