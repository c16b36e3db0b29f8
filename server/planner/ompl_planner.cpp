// The Planner's implementation: everything that touches OMPL lives in this file.
#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <list>
#include <mutex>
#include <unordered_map>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "absl/strings/str_format.h"
#include "planner/planner.hpp"
#include "planner/roadmap.hpp"
#include "planner/vertex_sight.hpp"

namespace roomwise::planner {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using domain::Point2;
using domain::TravelCost;

std::string show(Point2 p) { return absl::StrFormat("(%.3f, %.3f)", p.x_m, p.y_m); }

// Exact bit pattern of a point: the caches key on the very coordinates callers pass.
struct PointKey {
    std::uint64_t x = 0;
    std::uint64_t y = 0;
    friend bool operator==(const PointKey&, const PointKey&) = default;
};
PointKey key_of(Point2 p) {
    return {std::bit_cast<std::uint64_t>(p.x_m), std::bit_cast<std::uint64_t>(p.y_m)};
}
struct PointKeyHash {
    std::size_t operator()(const PointKey& k) const {
        return std::hash<std::uint64_t>{}(k.x * 0x9E3779B97F4A7C15ULL ^ (k.y + 0x632BE59BD9B4E019ULL));
    }
};
struct PairKey {
    PointKey a;
    PointKey b;
    friend bool operator==(const PairKey&, const PairKey&) = default;
};
struct PairKeyHash {
    std::size_t operator()(const PairKey& k) const {
        return PointKeyHash{}(k.a) * 31 + PointKeyHash{}(k.b);
    }
};

struct Attachment {
    int vertex = 0;
    double dist_m = 0.0;
};

Point2 to_point(const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return {v->values[0], v->values[1]};
}

// Uniform valid-state sampler with its own RNG seeded from the config: the roadmap then depends
// only on the seed, not on how many OMPL RNGs the process created before (a global sequence).
class SeededSampler final : public ob::ValidStateSampler {
public:
    SeededSampler(const ob::SpaceInformation* si, unsigned seed, std::size_t* calls)
        : ob::ValidStateSampler(si), rng_(seed), calls_(calls) {
        name_ = "roomwise_seeded_uniform";
    }
    bool sample(ob::State* state) override {
        const auto& b = si_->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
        auto* v = state->as<ob::RealVectorStateSpace::StateType>();
        for (unsigned i = 0; i < attempts_; ++i) {
            ++*calls_;
            v->values[0] = rng_.uniformReal(b.low[0], b.high[0]);
            v->values[1] = rng_.uniformReal(b.low[1], b.high[1]);
            if (si_->isValid(state)) return true;
        }
        return false;
    }
    bool sampleNear(ob::State* state, const ob::State* near, double distance) override {
        auto* v = state->as<ob::RealVectorStateSpace::StateType>();
        const auto* n = near->as<ob::RealVectorStateSpace::StateType>();
        for (unsigned i = 0; i < attempts_; ++i) {
            ++*calls_;
            v->values[0] = n->values[0] + rng_.uniformReal(-distance, distance);
            v->values[1] = n->values[1] + rng_.uniformReal(-distance, distance);
            if (si_->satisfiesBounds(state) && si_->isValid(state)) return true;
        }
        return false;
    }

private:
    ompl::RNG rng_;
    std::size_t* calls_;
};

// OMPL's motion checks done by the same exact grid traversal as ours (CollisionGrid::segment_free)
// rather than by discrete samples: roadmap edges, RRTConnect and PathSimplifier then agree with
// the final collision check and cannot clip a wall corner between two samples.
class GridMotionValidator final : public ob::MotionValidator {
public:
    GridMotionValidator(ob::SpaceInformation* si, const world::CollisionGrid* grid)
        : ob::MotionValidator(si), grid_(grid) {}
    bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
        return grid_->segment_free(to_point(s1), to_point(s2));
    }
    bool checkMotion(const ob::State* s1, const ob::State* s2,
                     std::pair<ob::State*, double>& last_valid) const override {
        if (checkMotion(s1, s2)) return true;
        const Point2 a = to_point(s1);
        const Point2 b = to_point(s2);
        const double step = grid_->grid().resolution_m() / 4.0;
        const int n = std::max(1, static_cast<int>(std::ceil(domain::distance_m(a, b) / step)));
        double t_valid = 0.0;
        for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / n;
            const Point2 p{a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)};
            if (!grid_->segment_free(a, p)) break;
            t_valid = t;
        }
        last_valid.second = t_valid;
        if (last_valid.first != nullptr) {
            si_->getStateSpace()->interpolate(s1, s2, t_valid, last_valid.first);
        }
        return false;
    }

private:
    const world::CollisionGrid* grid_;
};

}  // namespace

unsigned ensure_ompl_initialised(unsigned seed) {
    // OMPL's seed is process-wide and must be set before the first ompl::RNG is constructed;
    // a second setSeed is ignored with an error. So: once, under a static guard.
    static const unsigned effective = [seed] {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(seed);
        return seed;
    }();
    return effective;
}

/// A target this close to the start in line of sight is routed straight, without the roadmap.
constexpr double kDirectCheckM = 10.0;

class Planner::Impl {
public:
    Impl(const world::World& world, PlannerConfig config);

    /// `taut`: tighten each route (exact) or cost the anchor route as it is (coarse, faster).
    std::vector<std::optional<TravelCost>> estimate_many(Point2 from,
                                                         std::span<const Point2> targets,
                                                         bool taut) const;
    std::optional<TravelCost> estimate(Point2 from, Point2 to) const;
    absl::StatusOr<domain::Trajectory> plan(Point2 from, Point2 to,
                                            std::optional<double> start_yaw) const;
    absl::StatusOr<domain::Trajectory> plan_without_roadmap(Point2 from, Point2 to,
                                                            double time_s) const;
    absl::Status check_reachable(Point2 from, Point2 to) const;
    TravelCost cost_of(const std::vector<Point2>& pts) const;

    world::CollisionGrid grid_;
    PlannerConfig config_;
    RoadmapStats stats_;

private:
    struct Search {
        static constexpr int kUnknown = -2;
        Point2 from;
        Roadmap::Tree tree;
        // Per reached vertex, the farthest tree ancestor in line of sight (-1: the start point),
        // Theta*-style: the string-pulled prefix every candidate behind this vertex shares.
        // Computed on first use (anchor_of): a request costs a few targets' tree paths, not a
        // segment check per roadmap vertex (the what-if engine's profile had segment checks at
        // 30 % of its time). A search is shared between request threads; every thread computes
        // the same value for a vertex, so relaxed atomics are enough.
        std::unique_ptr<std::atomic<int>[]> anchor;
        // The targets' costs from this start, exact and coarse, once computed: an idle robot
        // asking again from where it stands gets its batch back without re-routing a target
        // (the what-if engine's profile had the per-target routes at a tenth of its time).
        // A route depends only on the tree and the target's attachment, so a cost is the
        // same whenever it is asked. Guarded, since a search is shared between threads.
        struct Costs {
            std::mutex mu;
            std::unordered_map<PointKey, std::optional<TravelCost>, PointKeyHash> taut, coarse;
        };
        std::unique_ptr<Costs> costs = std::make_unique<Costs>();
    };
    /// The anchor of `v` in `s` (see Search), computing it and its missing ancestors' once.
    int anchor_of(const Search& s, int v) const;

    absl::Status check_point(Point2 p, const char* what) const;
    absl::StatusOr<Point2> resolve_start(Point2 from) const;
    void build_roadmap(const world::World& world);
    int add_static_vertex(Point2 p);
    void connect_to_neighbours(int v);
    std::vector<Attachment> compute_attachment(Point2 p) const;
    std::vector<Attachment> attachment(Point2 p, bool cache) const;
    Search search_from(Point2 start) const;
    /// search_from, remembered for the last few starts: a coarse batch and the exact
    /// re-costing of its best targets share one search.
    std::shared_ptr<const Search> search_cached(Point2 start) const;
    std::optional<std::vector<Point2>> route(const Search& s, Point2 target,
                                             const std::vector<Attachment>& att) const;
    std::vector<Point2> string_pull(const std::vector<Point2>& pts) const;
    std::vector<Point2> tighten(std::vector<Point2> pts) const;
    std::optional<std::vector<Point2>> simplify(const std::vector<Point2>& pts) const;
    std::optional<std::vector<Point2>> rrt_connect(Point2 from, Point2 to, double time_s) const;

    std::shared_ptr<ob::RealVectorStateSpace> space_;
    ob::SpaceInformationPtr si_;
    Roadmap roadmap_;
    std::unordered_map<PointKey, int, PointKeyHash> static_vertex_;
    std::unique_ptr<VertexSight> sight_;  // of roadmap_ on grid_, once the roadmap is built

    mutable std::mutex mu_;  // guards the two caches below
    mutable std::unordered_map<PointKey, std::vector<Attachment>, PointKeyHash> attach_cache_;
    mutable std::unordered_map<PairKey, std::optional<TravelCost>, PairKeyHash> pair_cache_;

    mutable std::mutex search_mu_;  // guards recent_searches_ and search_index_
    using RecentSearches = std::list<std::pair<PointKey, std::shared_ptr<const Search>>>;
    mutable RecentSearches recent_searches_;  // LRU, most recent first
    mutable std::unordered_map<PointKey, RecentSearches::iterator, PointKeyHash> search_index_;
};

Planner::Impl::Impl(const world::World& world, PlannerConfig config)
    : grid_(world::CollisionGrid::inflate(world.grid, config.robot_radius_m)),
      config_(config) {
    ensure_ompl_initialised(config_.seed);
    const auto t0 = std::chrono::steady_clock::now();

    space_ = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    const auto lo = grid_.grid().origin();
    const auto hi = grid_.grid().max_corner();
    bounds.setLow(0, lo.x_m);
    bounds.setHigh(0, hi.x_m);
    bounds.setLow(1, lo.y_m);
    bounds.setHigh(1, hi.y_m);
    space_->setBounds(bounds);
    // OMPL's default motion-check step is 1% of the extent (~0.5 m here, a door's width): make it
    // at most half a cell so no wall can slip between two checked states.
    space_->setLongestValidSegmentFraction(grid_.grid().resolution_m() / 2.0 /
                                           space_->getMaximumExtent());
    si_ = std::make_shared<ob::SpaceInformation>(space_);
    const world::CollisionGrid* grid = &grid_;
    si_->setStateValidityChecker(
        [grid](const ob::State* s) { return grid->is_free(to_point(s)); });
    si_->setMotionValidator(std::make_shared<GridMotionValidator>(si_.get(), grid));
    si_->setup();

    build_roadmap(world);
    sight_ = std::make_unique<VertexSight>(grid_, roadmap_, config_.roadmap.max_sight_vertices);
    stats_.vertices = roadmap_.vertex_count();
    stats_.edges = roadmap_.edge_count();
    stats_.build_time = std::chrono::steady_clock::now() - t0;
}

void Planner::Impl::build_roadmap(const world::World& world) {
    std::size_t sampler_calls = 0;
    const unsigned seed = config_.seed;
    si_->setValidStateSamplerAllocator([seed, &sampler_calls](const ob::SpaceInformation* si) {
        return std::make_shared<SeededSampler>(si, seed, &sampler_calls);
    });
    auto prm = std::make_shared<og::PRMstar>(si_);
    prm->setProblemDefinition(std::make_shared<ob::ProblemDefinition>(si_));
    prm->setup();
    // A fixed number of milestones (not a time budget) keeps the roadmap deterministic; the
    // call bound stops the loop on a map without free space.
    const std::size_t want = config_.roadmap.samples;
    const std::size_t max_calls = std::max<std::size_t>(want, 1) * 2000;
    prm->growRoadmap(ob::PlannerTerminationCondition(
        [&] { return prm->milestoneCount() >= want || sampler_calls > max_calls; }));

    ob::PlannerData data(si_);
    prm->getPlannerData(data);
    for (unsigned i = 0; i < data.numVertices(); ++i) {
        roadmap_.add_vertex(to_point(data.getVertex(i).getState()));
    }
    std::vector<unsigned> out;
    for (unsigned i = 0; i < data.numVertices(); ++i) {
        data.getEdges(i, out);
        for (unsigned j : out) roadmap_.add_edge(static_cast<int>(i), static_cast<int>(j));
    }
    prm.reset();
    si_->clearValidStateSamplerAllocator();

    // Static targets become vertices so their costs are plain Dijkstra distances. Each door also
    // gets a portal vertex inside its room on the straight line through the doorway: uniform
    // samples rarely land in a 0.6 m gap, the portal makes every room reachable regardless.
    for (const auto& door : world.building.doors) {
        const int dv = add_static_vertex(door.position);
        const domain::Room* room = world.room(door.room_id);
        if (room == nullptr || dv < 0) continue;
        const Point2 q{std::clamp(door.position.x_m, room->x_min_m, room->x_max_m),
                       std::clamp(door.position.y_m, room->y_min_m, room->y_max_m)};
        const double d = domain::distance_m(door.position, q);
        if (d < 1e-9) continue;
        const double depth = config_.roadmap.door_portal_depth_m;
        Point2 inside{q.x_m + (q.x_m - door.position.x_m) / d * depth,
                      q.y_m + (q.y_m - door.position.y_m) / d * depth};
        if (!grid_.segment_free(door.position, inside)) continue;
        const int pv = add_static_vertex(inside);
        if (pv >= 0) roadmap_.add_edge(dv, pv);
    }
    for (const auto& s : world.building.stations) add_static_vertex(s.position);
    stats_.static_targets = static_vertex_.size();
    roadmap_.pack();
}

int Planner::Impl::add_static_vertex(Point2 p) {
    if (!grid_.is_free(p)) return -1;
    if (auto it = static_vertex_.find(key_of(p)); it != static_vertex_.end()) return it->second;
    const int v = roadmap_.add_vertex(p);
    static_vertex_.emplace(key_of(p), v);
    connect_to_neighbours(v);
    return v;
}

void Planner::Impl::connect_to_neighbours(int v) {
    const Point2 p = roadmap_.point(v);
    for (int u : roadmap_.nearest(p, config_.roadmap.attach_neighbours + 1)) {
        if (u != v && grid_.segment_free(p, roadmap_.point(u))) roadmap_.add_edge(u, v);
    }
}

absl::Status Planner::Impl::check_point(Point2 p, const char* what) const {
    if (!domain::is_finite(p)) {
        return absl::InvalidArgumentError(absl::StrCat(what, " ", show(p), " is not finite"));
    }
    if (!grid_.grid().contains(p)) {
        return absl::InvalidArgumentError(absl::StrCat(what, " ", show(p), " is outside the map"));
    }
    if (!grid_.is_free(p)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s %s is not free for the robot: occupied, unknown or within %.2f m of an obstacle",
            what, show(p), config_.robot_radius_m));
    }
    return absl::OkStatus();
}

absl::StatusOr<Point2> Planner::Impl::resolve_start(Point2 from) const {
    if (grid_.is_free(from)) return from;
    if (domain::is_finite(from) && grid_.grid().contains(from)) {
        // A robot that brushed a wall sits inside the inflation band; start from the free cell
        // next to it instead of refusing to move.
        if (auto snapped = grid_.nearest_free(from, config_.start_snap_m)) return *snapped;
    }
    return check_point(from, "start");
}

std::vector<Attachment> Planner::Impl::compute_attachment(Point2 p) const {
    std::vector<Attachment> out;
    if (!grid_.is_free(p)) return out;
    const std::size_t k = config_.roadmap.attach_neighbours;
    for (std::size_t tries = k; out.empty() && tries <= k * 16 && tries / 2 < roadmap_.vertex_count();
         tries *= 4) {
        for (int v : roadmap_.nearest(p, tries)) {
            if (grid_.segment_free(p, roadmap_.point(v))) {
                out.push_back({v, domain::distance_m(p, roadmap_.point(v))});
                if (out.size() >= k) break;
            }
        }
    }
    return out;
}

std::vector<Attachment> Planner::Impl::attachment(Point2 p, bool cache) const {
    if (auto it = static_vertex_.find(key_of(p)); it != static_vertex_.end()) {
        return {Attachment{it->second, 0.0}};
    }
    {
        std::lock_guard lock(mu_);
        if (auto it = attach_cache_.find(key_of(p)); it != attach_cache_.end()) return it->second;
    }
    auto att = compute_attachment(p);  // outside the lock: segment checks are the slow part
    if (cache) {
        std::lock_guard lock(mu_);
        if (attach_cache_.size() >= config_.roadmap.max_cached_points) attach_cache_.clear();
        attach_cache_.emplace(key_of(p), att);
    }
    return att;
}

Planner::Impl::Search Planner::Impl::search_from(Point2 start) const {
    Search s;
    s.from = start;
    std::vector<Roadmap::Source> sources;
    for (const auto& a : attachment(start, false)) sources.push_back({a.vertex, a.dist_m});
    s.tree = roadmap_.shortest_paths(sources);
    const std::size_t n = roadmap_.vertex_count();
    s.anchor = std::make_unique<std::atomic<int>[]>(n);
    for (std::size_t v = 0; v < n; ++v) s.anchor[v].store(Search::kUnknown, std::memory_order_relaxed);
    return s;
}

int Planner::Impl::anchor_of(const Search& s, int v) const {
    const auto known = [&](int u) { return s.anchor[static_cast<std::size_t>(u)].load(std::memory_order_relaxed); };
    if (const int a = known(v); a != Search::kUnknown) return a;
    // Up to the first ancestor whose anchor is known (or a source: attached to the start in
    // line of sight, anchor -1), then down again: a parent's anchor before its children's.
    std::vector<int> chain;
    for (int u = v; u >= 0 && known(u) == Search::kUnknown; u = s.tree.parent[static_cast<std::size_t>(u)]) {
        chain.push_back(u);
    }
    int a = -1;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const int u = *it;
        const int parent = s.tree.parent[static_cast<std::size_t>(u)];
        if (parent < 0) {
            a = -1;
        } else {
            const int pa = known(parent);
            // Vertex to vertex: the same pairs recur from every start (VertexSight).
            const bool sees = pa < 0 ? grid_.segment_free(s.from, roadmap_.point(u))
                                     : sight_->free(pa, u);
            a = sees ? pa : parent;
        }
        s.anchor[static_cast<std::size_t>(u)].store(a, std::memory_order_relaxed);
    }
    return a;
}

std::shared_ptr<const Planner::Impl::Search> Planner::Impl::search_cached(Point2 start) const {
    const PointKey key = key_of(start);
    {
        std::lock_guard lock(search_mu_);
        if (const auto hit = search_index_.find(key); hit != search_index_.end()) {
            recent_searches_.splice(recent_searches_.begin(), recent_searches_, hit->second);
            return hit->second->second;
        }
    }
    auto search = std::make_shared<const Search>(search_from(start));  // outside the lock
    std::lock_guard lock(search_mu_);
    if (const auto raced = search_index_.find(key); raced != search_index_.end()) {
        // Another thread searched from here meanwhile: the same tree; keep the stored one.
        recent_searches_.splice(recent_searches_.begin(), recent_searches_, raced->second);
        return raced->second->second;
    }
    recent_searches_.emplace_front(key, search);
    search_index_.emplace(key, recent_searches_.begin());
    while (recent_searches_.size() > std::max<std::size_t>(config_.roadmap.max_cached_searches, 1)) {
        search_index_.erase(recent_searches_.back().first);
        recent_searches_.pop_back();
    }
    return search;
}

std::vector<Point2> Planner::Impl::string_pull(const std::vector<Point2>& pts) const {
    if (pts.size() <= 2) return pts;
    std::vector<Point2> out{pts.front()};
    std::size_t anchor = 0;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        if (!grid_.segment_free(pts[anchor], pts[i + 1])) {
            out.push_back(pts[i]);
            anchor = i;
        }
    }
    out.push_back(pts.back());
    return out;
}

std::vector<Point2> Planner::Impl::tighten(std::vector<Point2> pts) const {
    // Roadmap vertices sit near, not at, the corners a taut path wraps: cut each corner as deep
    // as the grid allows (bisection on how far back along both segments), then drop vertices
    // made redundant. Deterministic, unlike OMPL's random shortcutting, and a few dozen segment
    // checks per path.
    constexpr int kPasses = 1;
    constexpr int kBisections = 5;
    for (int pass = 0; pass < kPasses && pts.size() > 2; ++pass) {
        std::vector<Point2> out{pts.front()};
        for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
            const Point2 prev = out.back();
            const Point2 c = pts[i];
            const Point2 next = pts[i + 1];
            const auto lerp = [](Point2 a, Point2 b, double t) {
                return Point2{a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)};
            };
            double lo = 0.0;
            double hi = 1.0;
            for (int k = 0; k < kBisections; ++k) {
                const double mid = (lo + hi) / 2;
                if (grid_.segment_free(lerp(c, prev, mid), lerp(c, next, mid))) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            if (lo > 0.0) {
                out.push_back(lerp(c, prev, lo));
                out.push_back(lerp(c, next, lo));
            } else {
                out.push_back(c);
            }
        }
        out.push_back(pts.back());
        pts = string_pull(out);
    }
    return pts;
}

std::optional<std::vector<Point2>> Planner::Impl::route(const Search& s, Point2 target,
                                                        const std::vector<Attachment>& att) const {
    if (domain::distance_m(s.from, target) < 1e-9) return std::vector<Point2>{s.from, target};
    // Nearby targets in line of sight need no roadmap at all.
    if (domain::distance_m(s.from, target) <= kDirectCheckM && grid_.segment_free(s.from, target)) {
        return std::vector<Point2>{s.from, target};
    }
    double best = std::numeric_limits<double>::infinity();
    int best_v = -1;
    for (const auto& a : att) {
        const double d = s.tree.dist_m[static_cast<std::size_t>(a.vertex)] + a.dist_m;
        if (d < best) {
            best = d;
            best_v = a.vertex;
        }
    }
    if (best_v < 0) return std::nullopt;
    // Target, then its vertex unless the vertex's anchor already sees the target, then the
    // anchor chain back to the start.
    std::vector<Point2> rev{target};
    int v = best_v;
    const auto point_of = [&](int u) { return u < 0 ? s.from : roadmap_.point(u); };
    if (!grid_.segment_free(point_of(anchor_of(s, v)), target)) {
        rev.push_back(roadmap_.point(v));
    }
    for (int u = anchor_of(s, v); u >= 0; u = anchor_of(s, u)) {
        rev.push_back(roadmap_.point(u));
    }
    rev.push_back(s.from);
    std::reverse(rev.begin(), rev.end());
    return rev;
}

TravelCost Planner::Impl::cost_of(const std::vector<Point2>& pts) const {
    // The length and rotation_rad() of make_trajectory(pts), without building the trajectory:
    // headings follow the segments, the first one's heading is the start's.
    TravelCost c;
    std::optional<double> heading;
    for (std::size_t i = 1; i < pts.size(); ++i) {
        const double len = domain::distance_m(pts[i - 1], pts[i]);
        if (len <= 1e-9) continue;
        c.length_m += len;
        const double h = std::atan2(pts[i].y_m - pts[i - 1].y_m, pts[i].x_m - pts[i - 1].x_m);
        if (heading) c.rotation_rad += std::abs(std::remainder(h - *heading, 2.0 * M_PI));
        heading = h;
    }
    c.battery_pct = config_.battery.position_pct_per_m * c.length_m +
                    config_.battery.angle_pct_per_rad * c.rotation_rad;
    c.duration_s = c.length_m / config_.speed_mps + c.rotation_rad / config_.turn_rate_radps;
    return c;
}

std::vector<std::optional<TravelCost>> Planner::Impl::estimate_many(
    Point2 from, std::span<const Point2> targets, bool taut) const {
    std::vector<std::optional<TravelCost>> out(targets.size());
    const auto start = resolve_start(from);
    if (!start.ok()) return out;
    const auto s = search_cached(*start);
    const auto route_cost = [&](std::size_t i) {
        if (!grid_.is_free(targets[i])) return;
        if (auto pts = route(*s, targets[i], attachment(targets[i], true))) {
            out[i] = cost_of(taut ? tighten(std::move(*pts)) : *pts);
        }
    };
    const std::size_t max_memo = config_.roadmap.max_costs_per_search;
    if (max_memo == 0) {
        for (std::size_t i = 0; i < targets.size(); ++i) route_cost(i);
        return out;
    }
    auto& memo = taut ? s->costs->taut : s->costs->coarse;
    std::vector<std::size_t> missing;
    {
        std::lock_guard lock(s->costs->mu);
        for (std::size_t i = 0; i < targets.size(); ++i) {
            if (auto it = memo.find(key_of(targets[i])); it != memo.end()) {
                out[i] = it->second;
            } else {
                missing.push_back(i);
            }
        }
    }
    if (missing.empty()) return out;
    for (const std::size_t i : missing) route_cost(i);  // outside the lock: the slow part
    std::lock_guard lock(s->costs->mu);
    if (memo.size() + missing.size() > max_memo) memo.clear();
    for (const std::size_t i : missing) memo.emplace(key_of(targets[i]), out[i]);
    return out;
}

std::optional<TravelCost> Planner::Impl::estimate(Point2 from, Point2 to) const {
    const PairKey k{key_of(from), key_of(to)};
    {
        std::lock_guard lock(mu_);
        if (auto it = pair_cache_.find(k); it != pair_cache_.end()) return it->second;
    }
    const Point2 t[1] = {to};
    auto c = estimate_many(from, t, /*taut=*/true).front();
    std::lock_guard lock(mu_);
    if (pair_cache_.size() >= config_.roadmap.max_cached_pairs) pair_cache_.clear();
    pair_cache_.emplace(k, c);
    return c;
}

std::optional<std::vector<Point2>> Planner::Impl::simplify(const std::vector<Point2>& pts) const {
    og::PathGeometric path(si_);
    ob::ScopedState<ob::RealVectorStateSpace> st(space_);
    for (const auto& p : pts) {
        st[0] = p.x_m;
        st[1] = p.y_m;
        path.append(st.get());
    }
    og::PathSimplifier ps(si_);
    ps.shortcutPath(path);
    ps.reduceVertices(path);
    std::vector<Point2> out;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(to_point(path.getState(i)));
    // OMPL checks motions with its own discretisation; accept its result only if ours agrees.
    for (std::size_t i = 1; i < out.size(); ++i) {
        if (!grid_.segment_free(out[i - 1], out[i])) return std::nullopt;
    }
    return out;
}

std::optional<std::vector<Point2>> Planner::Impl::rrt_connect(Point2 from, Point2 to,
                                                              double time_s) const {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
    ob::ScopedState<ob::RealVectorStateSpace> s(space_);
    ob::ScopedState<ob::RealVectorStateSpace> g(space_);
    s[0] = from.x_m;
    s[1] = from.y_m;
    g[0] = to.x_m;
    g[1] = to.y_m;
    pdef->setStartAndGoalStates(s, g);
    og::RRTConnect rrt(si_);
    rrt.setProblemDefinition(pdef);
    rrt.setup();
    if (rrt.solve(ob::timedPlannerTerminationCondition(time_s)) !=
        ob::PlannerStatus::EXACT_SOLUTION) {
        return std::nullopt;
    }
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    og::PathSimplifier ps(si_);
    ps.simplifyMax(*path);
    // RRTConnect's few vertices leave shortcutting stuck in poor local minima (a corner cut in
    // the wrong doorway); densify to ~0.5 m and shortcut again, as a fair baseline would.
    path->interpolate(std::max<unsigned>(
        2, static_cast<unsigned>(std::ceil(path->length() / 0.5))));
    ps.simplifyMax(*path);
    std::vector<Point2> out;
    for (std::size_t i = 0; i < path->getStateCount(); ++i) out.push_back(to_point(path->getState(i)));
    for (std::size_t i = 1; i < out.size(); ++i) {
        if (!grid_.segment_free(out[i - 1], out[i])) return std::nullopt;
    }
    return out;
}

absl::StatusOr<domain::Trajectory> Planner::Impl::plan(Point2 from, Point2 to,
                                                       std::optional<double> start_yaw) const {
    auto start = resolve_start(from);
    if (!start.ok()) return start.status();
    if (auto st = check_point(to, "goal"); !st.ok()) return st;
    const auto s = search_cached(*start);
    auto pts = route(*s, to, attachment(to, true));
    if (pts) {
        pts = tighten(std::move(*pts));
        if (auto shorter = simplify(*pts)) pts = std::move(shorter);
    } else {
        pts = rrt_connect(*start, to, config_.fallback_time_s);
    }
    if (!pts) {
        return absl::NotFoundError(
            absl::StrCat("no collision-free path from ", show(from), " to goal ", show(to)));
    }
    if (!(*start == from)) pts->insert(pts->begin(), from);
    return make_trajectory(*pts, start_yaw);
}

absl::StatusOr<domain::Trajectory> Planner::Impl::plan_without_roadmap(Point2 from, Point2 to,
                                                                       double time_s) const {
    auto start = resolve_start(from);
    if (!start.ok()) return start.status();
    if (auto st = check_point(to, "goal"); !st.ok()) return st;
    auto pts = rrt_connect(*start, to, time_s);
    if (!pts) {
        return absl::NotFoundError(absl::StrFormat(
            "RRTConnect found no path from %s to goal %s in %.2f s", show(from), show(to), time_s));
    }
    return make_trajectory(*pts);
}

absl::Status Planner::Impl::check_reachable(Point2 from, Point2 to) const {
    auto start = resolve_start(from);
    if (!start.ok()) return start.status();
    if (auto st = check_point(to, "goal"); !st.ok()) return st;
    // What route() finds a route for, without the search: the same point, a nearby goal in line
    // of sight, or a goal attached to a roadmap component the start is attached to (Dijkstra
    // from the start's attachments reaches exactly their components).
    const double d = domain::distance_m(*start, to);
    if (d < 1e-9 || (d <= kDirectCheckM && grid_.segment_free(*start, to))) return absl::OkStatus();
    const auto goal_att = attachment(to, true);
    for (const auto& a : attachment(*start, false)) {
        const int c = roadmap_.component(a.vertex);
        for (const auto& b : goal_att) {
            if (roadmap_.component(b.vertex) == c) return absl::OkStatus();
        }
    }
    return absl::NotFoundError(
        absl::StrCat("goal ", show(to), " is not reachable from ", show(from)));
}

// --- Planner: forwards to Impl ---------------------------------------------------------------

Planner::Planner(const world::World& world, PlannerConfig config)
    : impl_(std::make_unique<Impl>(world, config)) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

std::vector<std::optional<TravelCost>> Planner::estimate_many(
    Point2 from, std::span<const Point2> targets) const {
    return impl_->estimate_many(from, targets, /*taut=*/true);
}
std::vector<std::optional<TravelCost>> Planner::estimate_many_coarse(
    Point2 from, std::span<const Point2> targets) const {
    return impl_->estimate_many(from, targets, /*taut=*/false);
}
std::optional<TravelCost> Planner::estimate(Point2 from, Point2 to) const {
    return impl_->estimate(from, to);
}
absl::StatusOr<domain::Trajectory> Planner::plan(Point2 from, Point2 to,
                                                 std::optional<double> start_yaw_rad) const {
    return impl_->plan(from, to, start_yaw_rad);
}
absl::StatusOr<std::vector<domain::Trajectory>> Planner::plan_chain(
    domain::Pose2 from, std::span<const Point2> goals) const {
    std::vector<domain::Trajectory> legs;
    Point2 at = from.position();
    double yaw = from.yaw_rad;
    for (const auto& g : goals) {
        auto leg = impl_->plan(at, g, yaw);
        if (!leg.ok()) return leg.status();
        at = g;
        yaw = leg->back().orientation.yaw_rad();
        legs.push_back(std::move(*leg));
    }
    return legs;
}
absl::StatusOr<domain::Trajectory> Planner::plan_without_roadmap(Point2 from, Point2 to,
                                                                 double time_s) const {
    return impl_->plan_without_roadmap(from, to, time_s);
}
absl::Status Planner::check_reachable(Point2 from, Point2 to) const {
    return impl_->check_reachable(from, to);
}
const world::CollisionGrid& Planner::collision_grid() const { return impl_->grid_; }
const PlannerConfig& Planner::config() const { return impl_->config_; }
RoadmapStats Planner::roadmap_stats() const { return impl_->stats_; }
domain::TravelCost Planner::cost_of(const domain::Trajectory& t) const {
    TravelCost c;
    c.length_m = path_length_m(t);
    c.rotation_rad = rotation_rad(t);
    c.battery_pct = consumption_pct(t, impl_->config_.battery);
    c.duration_s = c.length_m / impl_->config_.speed_mps +
                   c.rotation_rad / impl_->config_.turn_rate_radps;
    return c;
}

}  // namespace roomwise::planner
