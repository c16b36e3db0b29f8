// What-if engine benchmark (issue 17): 10 robots, five simulated working days of 10 hours at
// 200 submissions per hour on the office, strategy aware, seed 1, in one process on one core.
// Prints wall and CPU time per day and in total, the target (<= 10 s) and the ratio against
// the real-fleet mode, whose figure is NOT measured here: it is docs/evaluation.md's measured
// ~120 s of wall time per simulated 10-hour day at 300x (122 s mean over 36 strategy-days),
// i.e. 600 s for five days.
// Usage: roomwise_bench_whatif [days, default 5] [robots, default 10] [rate, default 200]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "whatif/fleet_simulation.hpp"
#include "world/world.hpp"

namespace {

double cpu_s() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace roomwise;
    const int days = argc > 1 ? std::atoi(argv[1]) : 5;
    const int robots = argc > 2 ? std::atoi(argv[2]) : 10;
    const double rate = argc > 3 ? std::atof(argv[3]) : 200.0;
    constexpr double kTargetS = 10.0;
    constexpr double kRealFleetPerDayS = 120.0;  // docs/evaluation.md, "Speed" (not measured here)

    auto world = world::load_world(ROOMWISE_OFFICE_BUILDING);
    if (!world.ok()) {
        std::fprintf(stderr, "%s\n", std::string(world.status().message()).c_str());
        return 1;
    }
    std::ifstream in(ROOMWISE_DOOR_SCHEDULE);
    std::stringstream text;
    text << in.rdbuf();
    auto schedule = sim::DoorSchedule::parse(text.str());
    if (!schedule.ok()) {
        std::fprintf(stderr, "%s\n", std::string(schedule.status().message()).c_str());
        return 1;
    }
    whatif::FleetOptions o;
    o.robots = robots;
    o.day_hours = 10;
    o.rate_per_hour = rate;
    o.strategy = "aware";
    const auto wall_from = std::chrono::steady_clock::now();
    const double cpu_from = cpu_s();
    auto sim = whatif::FleetSimulation::create(*world, *schedule, o);
    if (!sim.ok()) {
        std::fprintf(stderr, "%s\n", std::string(sim.status().message()).c_str());
        return 1;
    }
    const double setup_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_from).count();
    std::printf("roomwise_bench_whatif: %d robots, %d day(s) of 10 h, %.0f submissions/h, office, aware, seed 1\n",
                robots, days, rate);
    std::printf("setup (world, roadmap, stores): %.2f s wall\n\n", setup_s);
    std::printf("| day | wall s | cpu s | submissions | requests | assignments | measurements |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    using namespace std::chrono;
    const sys_days monday = year{2027} / January / 4;
    for (int d = 1; d <= days; ++d) {
        const auto w0 = steady_clock::now();
        const double c0 = cpu_s();
        const auto before = (*sim)->counters();
        (*sim)->run_day(d, domain::Timestamp(monday + std::chrono::days((d - 1) / 5 * 7 + (d - 1) % 5) + hours(8)));
        const auto& after = (*sim)->counters();
        std::printf("| %d | %.2f | %.2f | %llu | %llu | %llu | %llu |\n", d,
                    duration<double>(steady_clock::now() - w0).count(), cpu_s() - c0,
                    static_cast<unsigned long long>(after.submissions - before.submissions),
                    static_cast<unsigned long long>(after.requests - before.requests),
                    static_cast<unsigned long long>(after.assignments - before.assignments),
                    static_cast<unsigned long long>(after.measurements - before.measurements));
        std::fflush(stdout);
    }
    const double wall = duration<double>(steady_clock::now() - wall_from).count();
    const double cpu = cpu_s() - cpu_from;
    const double real = kRealFleetPerDayS * days;
    long completed = 0;
    for (const auto& t : (*sim)->task_records()) {
        if (t.type == eval::TaskRecord::Type::kExecute && t.completed) ++completed;
    }
    std::printf("\n| figure | value |\n|---|---|\n");
    std::printf("| execute tasks completed | %ld |\n", completed);
    std::printf("| wall time, total | %.2f s |\n", wall);
    std::printf("| CPU time, total (one thread) | %.2f s |\n", cpu);
    std::printf("| target | <= %.0f s wall on one core (for 5 days) |\n", kTargetS * days / 5.0);
    std::printf("| real-fleet mode (docs/evaluation.md: ~%.0f s per day, not measured here) | %.0f s |\n",
                kRealFleetPerDayS, real);
    std::printf("| speed-up over the real fleet (wall) | %.1fx |\n", real / wall);
    std::printf("| target met | %s (busy machine? see docs/benchmarks.md) |\n", wall <= kTargetS * days / 5.0 ? "PASS" : "MISS");
    return 0;
}
