#include "fleet/soak_verdict.hpp"

#include <algorithm>
#include <cstdio>

namespace roomwise::bench {

SoakVerdict soak_verdict(std::span<const SoakSample> samples, const SoakLimits& limits) {
    SoakVerdict v;
    if (samples.empty()) return v;
    v.to = samples.back();
    v.from = samples.front();
    for (const auto& s : samples) {
        if (s.t_s <= v.to.t_s - limits.window_s) v.from = s;
    }
    const double allowed_backlog =
        std::max(limits.backlog_growth_tasks, limits.backlog_growth_share * v.from.pending);
    if (v.backlog_growth() > allowed_backlog) {
        v.outcome = SoakOutcome::kBacklog;
    } else {
        v.outcome =
            v.growth_mib() > limits.growth_limit_mib ? SoakOutcome::kFail : SoakOutcome::kPass;
    }
    return v;
}

const char* to_string(SoakOutcome outcome) {
    switch (outcome) {
        case SoakOutcome::kPass:
            return "PASS";
        case SoakOutcome::kFail:
            return "FAIL";
        case SoakOutcome::kBacklog:
            return "BACKLOG";
    }
    return "?";
}

std::string soak_line(const SoakVerdict& v, const SoakLimits& limits) {
    char buf[640];
    std::snprintf(
        buf, sizeof buf,
        "soak: server RSS %.1f MiB at t=%.0f s, %.1f MiB at t=%.0f s: growth %.2f MiB over the "
        "last %.0f s (limit %.1f MiB over the last %.0f s%s); pending tasks %.0f -> %.0f   %s",
        v.from.rss_mib, v.from.t_s, v.to.rss_mib, v.to.t_s, v.growth_mib(), v.window_s(),
        limits.growth_limit_mib, limits.window_s,
        v.window_s() < limits.window_s ? "; this run is shorter than the window" : "",
        v.from.pending, v.to.pending, to_string(v.outcome));
    std::string line = buf;
    if (v.outcome == SoakOutcome::kBacklog) {
        std::snprintf(buf, sizeof buf,
                      "\nsoak: the fleet fell behind its workload (%+.0f pending tasks over the "
                      "window): the server holds the backlog, so its RSS growth is no verdict on "
                      "its memory; run the soak at a workload the fleet keeps up with "
                      "(docs/benchmarks.md, soak)",
                      v.backlog_growth());
        line += buf;
    }
    return line;
}

}  // namespace roomwise::bench
