#pragma once

#include <chrono>
#include <optional>
#include <unordered_map>

#include "allocator/allocator.hpp"
#include "allocator/decision.hpp"

namespace roomwise::services {

/// What this server's in-flight task requests are about to claim (or just claimed), so that
/// requests deciding at the same time choose around each other instead of all racing for the
/// same best task. Without it, a fleet of idle robots asking together makes every decision pick
/// the same offer; all but one claim lose their race and decide again, multiplying database
/// transactions (docs/benchmarks.md, fleet). The database's row locks still decide every race
/// (a second server, or an expired reservation); this only avoids the pointless ones.
///
/// An offer is *in flight* from its decision until its claim settles (claimed or lost); in
/// flight, it is kept out of every other decision. Once settled it is kept out only of decisions
/// whose snapshot was loaded before it settled, since their snapshot may still show it pending;
/// a later snapshot shows the truth. Runner-ups that were not tried are released at once.
/// Entries are forgotten `hold` after they settled (or were reserved, should a claim never
/// settle). Not thread-safe: the Dispatcher guards it. Time is a parameter (steady clock), so
/// it is tested without sleeping.
class ClaimReservations {
public:
    using Time = std::chrono::steady_clock::time_point;

    explicit ClaimReservations(std::chrono::milliseconds hold) : hold_(hold) {}

    /// Adds to the exclusions of `options` what a decision on a snapshot loaded at
    /// `snapshot_loaded` must not offer; forgets entries past their hold at `now`.
    void exclude_reserved(allocator::AllocateOptions& options, Time snapshot_loaded, Time now);

    /// Whether `offer`, decided on a snapshot loaded at `snapshot_loaded`, touches what
    /// exclude_reserved would now leave out: something another decision reserved meanwhile.
    [[nodiscard]] bool conflicts(const allocator::Offer& offer, Time snapshot_loaded, Time now);

    /// Puts what `offer` would claim (its tasks, its door or its station) in flight.
    void reserve(const allocator::Offer& offer, Time now);

    /// The claim of `offer` committed or lost its race at `now`.
    void settle(const allocator::Offer& offer, Time now);

    /// Drops an offer that was not tried and will not be.
    void release(const allocator::Offer& offer);

    [[nodiscard]] std::size_t size() const {
        return tasks_.size() + doors_.size() + stations_.size();
    }

    struct Entry {
        Time reserved;
        std::optional<Time> settled;
    };

private:
    template <class F>
    void for_each_key(const allocator::Offer& offer, F&& f);

    std::chrono::milliseconds hold_;
    std::unordered_map<domain::TaskId, Entry> tasks_;
    std::unordered_map<domain::DoorId, Entry> doors_;
    std::unordered_map<domain::StationId, Entry> stations_;
};

}  // namespace roomwise::services
