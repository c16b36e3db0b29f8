#pragma once

#include <chrono>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "domain/building.hpp"
#include "domain/fleet_state.hpp"
#include "domain/open_possibility.hpp"
#include "domain/time.hpp"

namespace roomwise::allocator {

/// How the expected-cost policy reads the predictor: over a horizon, with what was just seen.
struct OutlookConfig {
    /// How far ahead open windows are looked for (seconds, > 0).
    double horizon_s = 3.0 * 3600.0;
    /// Sampling step of the window search (seconds, > 0); the thesis's table has hour slots.
    double step_s = 300.0;
    /// A time is in a good window when the door's open probability there is at least this.
    double good_p = 0.5;
    /// A door's last measurement holds for this long (seconds, >= 0; 0 ignores measurements):
    /// a door seen closed at t_c is taken as closed (p = 0) until t_c + hold, one seen open as
    /// open (p = 1); after that the prediction applies. Office doors found closed tend to stay
    /// closed for a while (a meeting, an absence); this is what makes a failed attempt's retry
    /// wait for the door's reopening. 300 s with the default predictor (auto), whose own
    /// persistence keeps a sticky door closed for longer (docs/prediction.md, "The default");
    /// the table alone does best with 600 s.
    double observation_hold_s = 300.0;
};

/// One open window of a door: [begin, end) with p >= good_p at every sample inside.
struct OpenWindow {
    domain::Timestamp begin{};
    domain::Timestamp end{};
};

/// The doors' open probabilities over [now, now + horizon] for one decision: the lookup's,
/// overridden by each door's last measurement while it holds (OutlookConfig::observation_hold_s), sampled at the
/// multiples of step (since the epoch, so samples fall on slot starts), each sample holding
/// until the next, and cached per door on first use. `informed == false` is the occupancy-blind view:
/// every door open with the same probability 0.5 at all times, no measurements used.
/// Not thread-safe (one per decision).
class DoorOutlook {
public:
    DoorOutlook(domain::Timestamp now, const domain::OpenPossibilityLookup& lookup,
                std::span<const domain::DoorState> doors, OutlookConfig config, bool informed);

    /// The probability that `door` is open for an arrival at `at` +- `half_width`.
    [[nodiscard]] double p_open(domain::DoorId door, domain::Timestamp at,
                                domain::Duration half_width) const;

    /// The first sample time >= `at` (and within the horizon) in a good window; nullopt if
    /// none.
    [[nodiscard]] std::optional<domain::Timestamp> next_good(domain::DoorId door,
                                                              domain::Timestamp at) const;
    /// The first sample time >= `at` (within the horizon) whose probability is at least
    /// `p_min`; `at` itself when its own sample is. nullopt if none. next_good is this with
    /// good_p; the attempt floor uses it with its floor (cached samples: cheap per chain).
    [[nodiscard]] std::optional<domain::Timestamp> next_at_least(domain::DoorId door,
                                                                  domain::Timestamp at,
                                                                  double p_min) const;

    /// The highest sampled open probability of `door` within the horizon (0 for a door whose
    /// samples are all 0).
    [[nodiscard]] double max_p(domain::DoorId door) const;

    [[nodiscard]] bool informed() const { return informed_; }

    /// The good windows of `door` within the horizon, in time order.
    [[nodiscard]] std::vector<OpenWindow> windows(domain::DoorId door) const;

    [[nodiscard]] const OutlookConfig& config() const { return config_; }
    [[nodiscard]] domain::Timestamp horizon_end() const;

private:
    /// `p` at `at`, or what `door` was last seen as while that measurement holds.
    [[nodiscard]] double faded(domain::DoorId door, domain::Timestamp at, double p) const;
    [[nodiscard]] const std::vector<double>& samples(domain::DoorId door) const;
    [[nodiscard]] domain::Timestamp sample_time(std::size_t k) const;

    domain::Timestamp now_;
    const domain::OpenPossibilityLookup& lookup_;
    OutlookConfig config_;
    bool informed_;
    domain::Timestamp base_;  ///< now rounded down to a multiple of step_s (slot-aligned samples)
    std::size_t sample_count_;
    struct Seen {
        domain::Timestamp at;
        bool open;
    };
    std::unordered_map<domain::DoorId, Seen> seen_;
    mutable std::unordered_map<domain::DoorId, std::vector<double>> samples_;
};

}  // namespace roomwise::allocator
