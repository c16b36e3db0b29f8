#include "app/sim_clock_start.hpp"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "domain/clock.hpp"

namespace roomwise::app {
namespace {

std::string rfc3339(domain::Timestamp t) {
    return absl::FormatTime(absl::RFC3339_full, absl::FromChrono(t), absl::UTCTimeZone());
}

}  // namespace

domain::Timestamp next_monday_morning(domain::Timestamp t) {
    using namespace std::chrono;
    auto day = floor<days>(t);
    weekday wd{sys_days{day}};
    auto ahead = (weekday(1) - wd).count();  // days until Monday, 0..6
    if (ahead == 0) ahead = 7;
    return sys_days{day} + days(ahead) + hours(8);
}

absl::StatusOr<SimClockStart> plan_sim_clock_start(const std::optional<SimClockParams>& stored,
                                                   std::optional<domain::Timestamp> requested_epoch,
                                                   double speed, domain::Timestamp wall,
                                                   bool reset) {
    SimClockStart out;
    out.clock.wall_anchor = wall;
    out.clock.speed = speed;
    out.clock.requested_epoch = requested_epoch;
    if (!stored) {
        out.clock.epoch = requested_epoch.value_or(next_monday_morning(wall));
        out.message = absl::StrCat("new simulated clock at ", rfc3339(out.clock.epoch),
                                   requested_epoch ? " (--sim-epoch)" : " (the next Monday 08:00 UTC)");
        return out;
    }
    const auto stored_now = domain::ScaledClock(stored->epoch, stored->speed, stored->wall_anchor).at(wall);
    // A clock stored before the requested epoch was kept was started with its epoch.
    const auto stored_request = stored->requested_epoch.value_or(stored->epoch);
    if (!requested_epoch || *requested_epoch == stored_request) {
        if (stored->speed == speed) {
            out.clock = *stored;
            out.clock.requested_epoch = stored_request;
        } else {
            out.clock.epoch = stored_now;
            out.clock.requested_epoch = stored_request;
        }
        out.message = absl::StrCat("simulated clock continued from the database at ",
                                   rfc3339(stored_now), stored->speed == speed ? "" : " (new speed)");
        return out;
    }
    out.clock.epoch = *requested_epoch;
    if (*requested_epoch >= stored_now) {
        out.message = absl::StrCat("simulated clock moved forward from ", rfc3339(stored_now),
                                   " to --sim-epoch ", rfc3339(*requested_epoch));
        return out;
    }
    if (!reset) {
        return absl::FailedPreconditionError(absl::StrCat(
            "--sim-epoch ", rfc3339(*requested_epoch), " is before the simulated time this database's ",
            "clock has reached (", rfc3339(stored_now), "; it was started with --sim-epoch ",
            rfc3339(stored_request), "). Starting there would turn simulated time back, and leases, ",
            "retry times and measurements are stored in it: pass --reset-sim-clock true to do it ",
            "on purpose, or give the original --sim-epoch (or none) to continue"));
    }
    out.turned_back = true;
    const auto back = std::chrono::duration<double>(stored_now - *requested_epoch).count();
    out.message = absl::StrCat("simulated clock RESET to --sim-epoch ", rfc3339(*requested_epoch),
                               " (--reset-sim-clock): turned back ", back, " s from ",
                               rfc3339(stored_now));
    return out;
}

}  // namespace roomwise::app
