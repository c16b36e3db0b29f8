#pragma once

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "domain/time.hpp"

namespace roomwise::app {

/// The parameters of a simulated clock: time = epoch + speed x (wall - wall_anchor), and the
/// `--sim-epoch` it was started with (nullopt: none was given, the default epoch was used).
struct SimClockParams {
    domain::Timestamp epoch{};
    domain::Timestamp wall_anchor{};
    double speed = 1.0;
    std::optional<domain::Timestamp> requested_epoch;
};

/// What the server starts with, and the sentence it logs about it.
struct SimClockStart {
    SimClockParams clock;
    std::string message;
    bool turned_back = false;  ///< --reset-sim-clock moved simulated time backwards
};

/// The next Monday 08:00 UTC after `t` (never `t`'s own day): a simulation starts on a
/// working-day morning.
[[nodiscard]] domain::Timestamp next_monday_morning(domain::Timestamp t);

/// Decides the simulated clock at start-up (docs/decisions.md, "Simulated time"):
/// - nothing stored: start at `requested_epoch`, or the next Monday 08:00 after `wall`;
/// - stored, and `requested_epoch` is absent or the one the stored clock was started with:
///   continue the stored clock (at a new `speed`, from its current time), so a restart with
///   unchanged settings never moves simulated time backwards;
/// - a different `requested_epoch` at or after the stored clock's current time: start there
///   (time jumps forward, as an evaluation's next day does);
/// - a different `requested_epoch` before it: FAILED_PRECONDITION naming both times, unless
///   `reset` (--reset-sim-clock), which turns the clock back on purpose.
/// `wall` is the wall time of the start (the new anchor). `speed` > 0.
[[nodiscard]] absl::StatusOr<SimClockStart> plan_sim_clock_start(
    const std::optional<SimClockParams>& stored, std::optional<domain::Timestamp> requested_epoch,
    double speed, domain::Timestamp wall, bool reset);

}  // namespace roomwise::app
