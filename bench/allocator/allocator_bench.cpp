// Allocator::decide latency with the real planner and open-possibility table for 10 .. 10,000
// pending execute tasks, against the naive baseline (one OMPL plan per candidate's first leg),
// then the whole request path (Dispatcher::request_task) against an embedded PostgreSQL.
// Everything is measured in one run. Usage: roomwise_bench_allocator [building.yaml]
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <tuple>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "allocator/allocator.hpp"
#include "allocator/open_possibility_table.hpp"
#include "db/building_repository.hpp"
#include "db/connection_pool.hpp"
#include "db/embedded_postgres.hpp"
#include "db/migrator.hpp"
#include "db/task_repository.hpp"
#include "domain/clock.hpp"
#include "planner/planner.hpp"
#include "services/dispatcher.hpp"
#include "world/world.hpp"

namespace {

using namespace roomwise;
using domain::Point2;
using Steady = std::chrono::steady_clock;

constexpr int kRequests = 200;
constexpr int kBaselineCandidates = 50;
constexpr double kBaselineBudgetS = 1.0;
constexpr int kPathRequests = 200;
constexpr double kDecideTargetMs = 5.0;
constexpr double kPathTargetMs = 20.0;
constexpr double kChainShare = 0.2;

double ms_since(Steady::time_point t0) {
    return std::chrono::duration<double, std::milli>(Steady::now() - t0).count();
}

/// CPU time of the calling thread, ms: unlike wall time, not inflated when other processes
/// take the core away (the machine is shared; see docs/benchmarks.md).
double thread_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
    return v[std::min(i, v.size() - 1)];
}

const char* verdict(double value, double target) { return value <= target ? "PASS" : "MISS"; }

/// One generated task before it gets an id: target, priority, age; chain_len > 0 on a chain's
/// first task (the next chain_len - 1 entries are its followers).
struct Spec {
    Point2 target;
    std::optional<domain::RoomId> room;
    int priority = 2;
    int age_s = 0;
    int chain_len = 1;
};

/// `n` tasks, ~20 % of them in chains of 2-4, targets uniform over the free (inflated) grid.
std::vector<Spec> make_specs(int n, std::mt19937& rng, const planner::Planner& planner,
                             const world::World& world) {
    const auto lo = world.grid.origin();
    const auto hi = world.grid.max_corner();
    std::uniform_real_distribution<double> ux(lo.x_m, hi.x_m);
    std::uniform_real_distribution<double> uy(lo.y_m, hi.y_m);
    std::uniform_int_distribution<int> prio(domain::kMinExecutePriority,
                                            domain::kMaxExecutePriority);
    std::uniform_int_distribution<int> age(0, 1800);
    std::uniform_int_distribution<int> chain_len(2, 4);
    std::vector<Spec> specs;
    const int chained = static_cast<int>(kChainShare * n);
    while (static_cast<int>(specs.size()) < n) {
        const int remaining = n - static_cast<int>(specs.size());
        int len = 1;
        if (static_cast<int>(specs.size()) < chained && remaining >= 2) {
            len = std::min(chain_len(rng), remaining);
        }
        for (int k = 0; k < len; ++k) {
            Point2 p;
            do {
                p = {ux(rng), uy(rng)};
            } while (!planner.collision_grid().is_free(p));
            specs.push_back({p, world.building.room_at(p), prio(rng), age(rng), k == 0 ? len : 0});
        }
    }
    return specs;
}

/// The in-memory snapshot the repository would load for `specs` (ids 1..n).
domain::AllocationSnapshot make_snapshot(const std::vector<Spec>& specs, domain::Timestamp now,
                                         const domain::Building& building) {
    domain::AllocationSnapshot s;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        domain::Task t;
        t.id = static_cast<domain::TaskId>(i + 1);
        t.target_id = t.id;
        t.target = specs[i].target;
        t.target_room = specs[i].room;
        t.priority = specs[i].priority;
        t.created_at = now - std::chrono::seconds(specs[i].age_s);
        if (specs[i].chain_len == 0) t.dependency = t.id - 1;
        s.pending_execute.push_back(t);
        s.unfinished_ids.push_back(t.id);
    }
    for (const auto& d : building.doors) {
        s.doors.push_back({d, std::nullopt, std::nullopt, false});
    }
    for (const auto& st : building.stations) s.stations.push_back({st});
    return s;
}

std::vector<domain::TaskRequest> make_requests(int n, std::mt19937& rng,
                                               const planner::Planner& planner,
                                               const world::World& world) {
    const auto lo = world.grid.origin();
    const auto hi = world.grid.max_corner();
    std::uniform_real_distribution<double> ux(lo.x_m, hi.x_m);
    std::uniform_real_distribution<double> uy(lo.y_m, hi.y_m);
    std::uniform_real_distribution<double> yaw(-3.14159, 3.14159);
    std::vector<domain::TaskRequest> out;
    for (int i = 0; i < n; ++i) {
        Point2 p;
        do {  // corridor: free and in no room
            p = {ux(rng), uy(rng)};
        } while (!planner.collision_grid().is_free(p) || world.building.room_at(p));
        out.push_back({"bench-" + std::to_string(i % 8), 80.0, {p.x_m, p.y_m, yaw(rng)}});
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    const char* path = argc > 1 ? argv[1] : ROOMWISE_OFFICE_BUILDING;
    auto world = world::load_world(path);
    if (!world.ok()) {
        std::fprintf(stderr, "%s\n", std::string(world.status().message()).c_str());
        return 1;
    }
    // Every decision from a pose the planner has no tree for yet (the harder case: a robot that
    // moved since it last asked). The server keeps 256 trees, so the same 200 poses would be
    // reused from the second row on; 8 still lets one decision's exact pass reuse the tree
    // of its coarse pass, as in the server.
    planner::PlannerConfig pconfig;
    pconfig.roadmap.max_cached_searches = 8;
    const planner::Planner planner(*world, pconfig);
    allocator::OpenPossibilityTable table;
    table.set_priors(world->building);
    const domain::SystemClock clock;
    const domain::Timestamp now = clock.now();
    {  // a week of learned slots so possibilities are not all priors
        std::mt19937 rng(3);
        std::bernoulli_distribution open(0.6);
        for (const auto& d : world->building.doors) {
            for (int h = 0; h < 7 * 24; ++h)
                table.record(d.id, now - std::chrono::hours(h), open(rng));
        }
    }
    const allocator::Allocator alloc(world->building, planner, table);
    const domain::CostModel model;

    std::mt19937 rng(11);
    const auto requests = make_requests(kRequests, rng, planner, *world);

    std::printf("Allocator benchmark: %s (%zu doors, %zu stations), planner seed %u\n", path,
                world->building.doors.size(), world->building.stations.size(), pconfig.seed);
    std::printf(
        "decide(): %d requests from random corridor poses, battery 80 %%, first request "
        "(cold attach) excluded from p50/p99\n\n",
        kRequests);
    std::printf("%-46s %8s %10s %10s %10s %8s %6s %10s %10s\n", "row", "chains", "p50 ms", "p99 ms",
                "target", "kind", "", "cpu p50", "cpu p99");

    std::vector<Spec> specs_1000;
    domain::AllocationSnapshot snap_1000;
    double decide_p50_1000 = 0.0;
    std::size_t chains_1000 = 0;
    for (const int n : {10, 100, 1000, 10000}) {
        std::mt19937 trng(100 + n);
        auto specs = make_specs(n, trng, planner, *world);
        auto snap = make_snapshot(specs, now, world->building);
        std::vector<double> ms;
        std::vector<double> cpu;
        std::size_t chains = 0;
        int execute = 0;
        for (int r = 0; r < kRequests; ++r) {
            const double c0 = thread_cpu_ms();
            const auto t0 = Steady::now();
            const auto d = alloc.decide(now, requests[static_cast<std::size_t>(r)], snap, model);
            const double dt = ms_since(t0);
            if (r > 0) {
                ms.push_back(dt);
                cpu.push_back(thread_cpu_ms() - c0);
            }
            chains = d.stats.chains;
            execute += d.kind == allocator::DecisionKind::kExecute ? 1 : 0;
        }
        const double p50 = percentile(ms, 0.5);
        const double p99 = percentile(ms, 0.99);
        char row[64];
        std::snprintf(row, sizeof row, "decide, %d pending", n);
        char kind[32];
        std::snprintf(kind, sizeof kind, "%d/%d ex", execute, kRequests);
        const double cpu50 = percentile(cpu, 0.5);
        const double cpu99 = percentile(cpu, 0.99);
        if (n == 1000) {
            std::printf("%-46s %8zu %10.3f %10.3f %10s %8s %6s %10.3f %10.3f\n", row, chains, p50,
                        p99, "<= 5", kind, verdict(p99, kDecideTargetMs), cpu50, cpu99);
            specs_1000 = specs;
            snap_1000 = snap;
            decide_p50_1000 = p50;
            chains_1000 = chains;
        } else {
            std::printf("%-46s %8zu %10.3f %10.3f %10s %8s %6s %10.3f %10.3f\n", row, chains, p50,
                        p99, "-", kind, "", cpu50, cpu99);
        }
    }

    // The same 1000 pending with the expected-cost policy (docs/cost-model.md), and with its
    // fleet assignment over 7 other robots free within 0..6 minutes. Worst case: the others at
    // other requests' poses, new at every decision (each of their coarse batches is a search of
    // its own). Steady state: a robot's free position (the last goal of its work) changes only
    // when it asks, so between two decisions one of the 7 moves (one new search, the others'
    // trees reused, as the server's planner keeps them).
    enum class Fleet { kOff, kFreshPoses, kOneMovesPerRequest };
    const auto expected_row = [&](const char* label, Fleet mode) {
        const bool fleet = mode != Fleet::kOff;
        std::vector<Point2> others(7);
        for (std::size_t k = 0; k < others.size(); ++k) {
            others[k] = requests[(k + 101) % static_cast<std::size_t>(kRequests)].pose.position();
        }
        allocator::AllocatorConfig econfig;
        econfig.policy = allocator::DispatchPolicy::kExpected;
        econfig.expected.fleet.enabled = fleet;
        const allocator::Allocator expected(world->building, planner, table, econfig);
        std::vector<double> ms;
        std::vector<double> cpu;
        int execute = 0;
        int yielded = 0;
        std::size_t deferred = 0;
        for (int r = 0; r < kRequests; ++r) {
            allocator::AllocateOptions options;
            if (mode == Fleet::kOneMovesPerRequest) {
                others[static_cast<std::size_t>(r) % others.size()] =
                    requests[static_cast<std::size_t>((r + 50) % kRequests)].pose.position();
            }
            for (std::size_t k = 0; fleet && k < others.size(); ++k) {
                const Point2 at =
                    mode == Fleet::kFreshPoses
                        ? requests[(static_cast<std::size_t>(r) + k + 1) % static_cast<std::size_t>(kRequests)].pose.position()
                        : others[k];
                options.other_robots.push_back({"other-" + std::to_string(k), at,
                                                now + std::chrono::seconds(60 * k)});
            }
            const double c0 = thread_cpu_ms();
            const auto t0 = Steady::now();
            const auto d = expected.decide(now, requests[static_cast<std::size_t>(r)], snap_1000,
                                           model, options);
            const double dt = ms_since(t0);
            if (r > 0) {
                ms.push_back(dt);
                cpu.push_back(thread_cpu_ms() - c0);
            }
            execute += d.kind == allocator::DecisionKind::kExecute ? 1 : 0;
            yielded += static_cast<int>(d.stats.fleet_yielded);
            deferred = d.stats.deferred;
        }
        char kind[32];
        std::snprintf(kind, sizeof kind, "%d/%d ex", execute, kRequests);
        const double p99 = percentile(ms, 0.99);
        std::printf("%-46s %8zu %10.3f %10.3f %10s %8s %6s %10.3f %10.3f  (%zu deferred", label,
                    chains_1000, percentile(ms, 0.5), p99, "<= 5", kind,
                    verdict(p99, kDecideTargetMs), percentile(cpu, 0.5), percentile(cpu, 0.99),
                    deferred);
        if (fleet) std::printf(", %d of %d gave their best chain to another robot", yielded, kRequests);
        std::printf(")\n");
    };
    expected_row("decide, 1000 pending, --dispatch-policy expected", Fleet::kOff);
    expected_row("  ... --fleet-assignment, 7 others, steady", Fleet::kOneMovesPerRequest);
    expected_row("  ... --fleet-assignment, 7 others, all new", Fleet::kFreshPoses);

    // Where decide's time goes at 1000: the one estimate_many from the pose over every chain
    // head, door and station, alone (same requests, targets already attached).
    std::vector<Point2> heads;
    for (const auto& t : snap_1000.pending_execute) {
        if (!t.dependency) heads.push_back(t.target);
    }
    {
        std::vector<Point2> targets = heads;
        for (const auto& d : world->building.doors) targets.push_back(d.position);
        for (const auto& st : world->building.stations) targets.push_back(st.position);
        // Each timing includes its own search: this planner remembers the searches of its last
        // 8 starts (above), and the 200 poses run through in order, so none is reused.
        for (const bool coarse : {false, true}) {
            std::vector<double> ms;
            for (int r = 0; r < kRequests; ++r) {
                const auto from = requests[static_cast<std::size_t>(r)].pose.position();
                const auto t0 = Steady::now();
                const auto e = coarse ? planner.estimate_many_coarse(from, targets)
                                      : planner.estimate_many(from, targets);
                ms.push_back(ms_since(t0));
                (void)e;
            }
            std::printf("%-46s %8zu %10.3f %10.3f %10s\n",
                        coarse ? "1000: estimate_many_coarse from the pose alone"
                               : "1000: estimate_many (exact) from the pose alone",
                        targets.size(), percentile(ms, 0.5), percentile(ms, 0.99), "-");
        }
    }

    // Naive baseline: OMPL RRTConnect + simplify for each candidate's first leg, on a subset.
    double naive_ms = 0.0;
    int naive_failed = 0;
    for (int i = 0; i < kBaselineCandidates; ++i) {
        const auto from = requests[static_cast<std::size_t>(i % kRequests)].pose.position();
        const auto to = heads[static_cast<std::size_t>(i * 7) % heads.size()];
        const auto t0 = Steady::now();
        const auto traj = planner.plan_without_roadmap(from, to, kBaselineBudgetS);
        naive_ms += ms_since(t0);
        naive_failed += traj.ok() ? 0 : 1;
    }
    const double naive_per_candidate = naive_ms / kBaselineCandidates;
    const double naive_decide = naive_per_candidate * static_cast<double>(chains_1000);
    char naive_row[96];
    std::snprintf(naive_row, sizeof naive_row, "naive, 1000 pending (%d measured, x%zu/%d)",
                  kBaselineCandidates, chains_1000, kBaselineCandidates);
    std::printf("%-46s %8zu %10.1f %10s %10s %8s %6s\n", naive_row, chains_1000, naive_decide, "-",
                "-", "", "");
    std::printf("%-46s %8s %9.0fx\n", "ratio naive / decide p50 at 1000", "",
                naive_decide / decide_p50_1000);
    std::printf("(naive: %.1f ms per candidate first leg, %d of %d failed within %.1f s)\n\n",
                naive_per_candidate, naive_failed, kBaselineCandidates, kBaselineBudgetS);

    // Whole request path against an embedded PostgreSQL with the 1,000 tasks, twice: a cluster
    // with fsync off (as the tests run) and a fresh one with fsync on (a user's database).
    const auto root = std::filesystem::temp_directory_path() /
                      ("roomwise-bench-alloc-" + std::to_string(getpid()));
    struct PathFigures {
        std::vector<double> total_ms;
        std::vector<double> release_ms;
        std::vector<std::size_t> pending_seen;
        int executes = 0;
        int errors = 0;
        double fill_ms = 0;
        /// (stage, mean ms, p99 ms) from the dispatcher's stage histograms.
        std::vector<std::tuple<std::string, double, double>> stages;
    };
    const auto run_path = [&](bool durable) -> std::optional<PathFigures> {
        PathFigures f;
        db::EmbeddedPostgresConfig pgc;
        pgc.data_dir = root / (durable ? "fsync-on" : "fsync-off") / "pgdata";
        pgc.durable = durable;
        auto pg = db::EmbeddedPostgres::start(pgc);
        if (!pg.ok()) {
            std::fprintf(stderr, "postgres: %s\n", std::string(pg.status().message()).c_str());
            return std::nullopt;
        }
        {
            db::ConnectionPool pool({(*pg)->connection_url(), 4});
            db::Migrator migrator(pool, db::kDefaultMigrationsDir);
            auto applied = migrator.apply();
            db::BuildingRepository buildings(pool);
            auto loaded = buildings.load_building(world->building);
            if (!applied.ok() || !loaded.ok()) {
                std::fprintf(stderr, "setup failed\n");
                return std::nullopt;
            }
            db::TaskRepository tasks(pool);
            const auto t_fill = Steady::now();
            for (std::size_t i = 0; i < specs_1000.size();) {
                const int len = std::max(1, specs_1000[i].chain_len);
                std::vector<db::NewExecuteTask> chain;
                for (int k = 0; k < len; ++k) {
                    const auto& s = specs_1000[i + static_cast<std::size_t>(k)];
                    chain.push_back({s.target, s.room, s.priority, std::nullopt, std::nullopt, ""});
                }
                const auto at = now - std::chrono::seconds(specs_1000[i].age_s);
                const bool ok = len == 1 ? tasks.create_execute_task(chain.front(), at).ok()
                                         : tasks.create_chain(chain, at).ok();
                if (!ok) {
                    std::fprintf(stderr, "task creation failed\n");
                    return std::nullopt;
                }
                i += static_cast<std::size_t>(len);
            }
            f.fill_ms = ms_since(t_fill);

            services::Dispatcher dispatcher(tasks, alloc, planner, world->building, clock,
                                            [&] { return model; }, {});
            for (int r = 0; r < kPathRequests + 1; ++r) {
                const auto& req = requests[static_cast<std::size_t>(r % kRequests)];
                const auto t0 = Steady::now();
                auto a = dispatcher.request_task(req);
                const double dt = ms_since(t0);
                if (r > 0) f.total_ms.push_back(dt);
                if (!a.ok()) {
                    ++f.errors;
                    continue;
                }
                f.executes += a->kind == allocator::DecisionKind::kExecute ? 1 : 0;
                // Release what was claimed so ~1,000 stay pending: a failed result puts an
                // execute task back to Pending (gather/charging tasks end in Error and free
                // their target).
                const auto t1 = Steady::now();
                for (auto it = a->tasks.rbegin(); it != a->tasks.rend(); ++it) {
                    (void)tasks.record_result(it->id, it->attempt_token, db::TaskOutcome::kFailed,
                                              "bench release", clock.now());
                }
                f.release_ms.push_back(ms_since(t1));
                if (r % 50 == 0) {
                    f.pending_seen.push_back(tasks.load_snapshot().pending_execute.size());
                }
            }
            for (const auto& [name, h] : dispatcher.stages().named()) {
                f.stages.emplace_back(name, h->count() ? 1e3 * h->sum_seconds() / h->count() : 0.0,
                                      1e3 * h->quantile(0.99));
            }
        }
        (void)(*pg)->stop();
        return f;
    };
    const auto off = run_path(false);
    const auto on = off ? run_path(true) : std::nullopt;
    std::error_code ec;
    std::filesystem::remove_all(root, ec);
    if (!off || !on) return 1;

    std::printf(
        "Request path (Dispatcher::request_task: snapshot, decide, claim in one statement, "
        "plan)\nembedded PostgreSQL 15, pool 4, two fresh clusters in one run: fsync off "
        "(durable=false) and fsync on (durable=true); %zu tasks inserted in %.0f ms (off) / "
        "%.0f ms (on)\n",
        specs_1000.size(), off->fill_ms, on->fill_ms);
    std::printf("%-46s %5s %8s %10s %10s %10s %8s %6s %10s\n", "row", "fsync", "n", "p50 ms",
                "p99 ms", "target", "kind", "", "p99 on/off");
    for (const auto* f : {&*off, &*on}) {
        const bool durable = f == &*on;
        char kind[32];
        std::snprintf(kind, sizeof kind, "%d/%d ex", f->executes, kPathRequests + 1);
        const double p99 = percentile(f->total_ms, 0.99);
        char ratio[32] = "";
        if (durable) {
            std::snprintf(ratio, sizeof ratio, "%.2fx", p99 / percentile(off->total_ms, 0.99));
        }
        std::printf("%-46s %5s %8d %10.3f %10.3f %10s %8s %6s %10s\n",
                    "request_task, ~1000 pending", durable ? "on" : "off", kPathRequests,
                    percentile(f->total_ms, 0.5), p99, "<= 20", kind, verdict(p99, kPathTargetMs),
                    ratio);
    }
    for (const auto* f : {&*off, &*on}) {
        const bool durable = f == &*on;
        char ratio[32] = "";
        if (durable) {
            std::snprintf(ratio, sizeof ratio, "%.2fx",
                          percentile(f->release_ms, 0.99) / percentile(off->release_ms, 0.99));
        }
        std::printf("%-46s %5s %8d %10.3f %10.3f %10s %8s %6s %10s\n",
                    "  release (record_result failed, not timed)", durable ? "on" : "off",
                    kPathRequests, percentile(f->release_ms, 0.5), percentile(f->release_ms, 0.99),
                    "-", "", "", ratio);
    }
    std::printf("dispatcher stages (its histograms; p99 interpolated in buckets <= 1.28x apart):\n");
    std::printf("%-46s %5s %10s %10s %10s\n", "stage", "fsync", "mean ms", "p99 ms", "p99 on/off");
    for (std::size_t i = 0; i < off->stages.size(); ++i) {
        for (const auto* f : {&*off, &*on}) {
            const bool durable = f == &*on;
            const auto& [name, mean, p99] = f->stages[i];
            char ratio[32] = "";
            if (durable && std::get<2>(off->stages[i]) > 0) {
                std::snprintf(ratio, sizeof ratio, "%.2fx", p99 / std::get<2>(off->stages[i]));
            }
            std::printf("  %-44s %5s %10.3f %10.3f %10s\n", name.c_str(), durable ? "on" : "off",
                        mean, p99, ratio);
        }
    }
    int rc = 0;
    for (const auto* f : {&*off, &*on}) {
        std::printf("pending execute tasks seen every 50 requests (fsync %s):",
                    f == &*on ? "on" : "off");
        for (auto n : f->pending_seen) std::printf(" %zu", n);
        std::printf("; errors %d\n", f->errors);
        if (f->errors > 0) rc = 1;
    }
    return rc;
}
