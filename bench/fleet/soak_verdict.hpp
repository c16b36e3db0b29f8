#pragma once

#include <span>
#include <string>

namespace roomwise::bench {

/// One sample of a soak: seconds into the loaded phase, the server's resident memory (MiB) and
/// the pending tasks at that moment.
struct SoakSample {
    double t_s = 0.0;
    double rss_mib = 0.0;
    double pending = 0.0;
};

struct SoakLimits {
    double window_s = 300.0;        ///< the last five minutes
    double growth_limit_mib = 2.0;  ///< issue 19: RSS growth over the window
    /// The backlog is flat when pending grew over the window by at most this many tasks, or by
    /// at most `backlog_growth_share` of the pending at the window's start, whichever is larger
    /// (a flat queue still moves by tens of tasks as robots take and return work).
    double backlog_growth_tasks = 50.0;
    double backlog_growth_share = 0.5;
};

/// What the soak's last line says.
enum class SoakOutcome {
    kPass,     ///< backlog flat, RSS growth within the limit
    kFail,     ///< backlog flat, RSS grew beyond the limit: the server's own memory grows
    kBacklog,  ///< the fleet fell behind its workload: the server holds a growing backlog, so
               ///< the RSS growth is no verdict on its memory (run at a sustainable workload)
};

struct SoakVerdict {
    SoakOutcome outcome = SoakOutcome::kPass;
    SoakSample from;  ///< the sample `window_s` before the last (or the first, in a shorter run)
    SoakSample to;    ///< the last sample
    [[nodiscard]] double window_s() const { return to.t_s - from.t_s; }
    [[nodiscard]] double growth_mib() const { return to.rss_mib - from.rss_mib; }
    [[nodiscard]] double backlog_growth() const { return to.pending - from.pending; }
};

/// The soak verdict over `samples` (time order, at least one).
[[nodiscard]] SoakVerdict soak_verdict(std::span<const SoakSample> samples,
                                       const SoakLimits& limits = {});

/// "PASS", "FAIL" or "BACKLOG".
[[nodiscard]] const char* to_string(SoakOutcome outcome);

/// The soak's last line: RSS and pending at the window's start and end, the growth, the verdict
/// and, for BACKLOG, why it is not a memory verdict.
[[nodiscard]] std::string soak_line(const SoakVerdict& v, const SoakLimits& limits = {});

}  // namespace roomwise::bench
