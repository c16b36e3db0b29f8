#include "services/claim_reservations.hpp"

#include <gtest/gtest.h>

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;
using Time = ClaimReservations::Time;

allocator::Offer execute(std::vector<domain::TaskId> ids) {
    allocator::Offer o;
    o.type = domain::TaskType::kExecute;
    o.task_ids = std::move(ids);
    return o;
}

allocator::Offer gather(domain::DoorId door) {
    allocator::Offer o;
    o.type = domain::TaskType::kGatherEnvironmentInfo;
    o.goals.push_back({door, std::nullopt, {0, 0}, {}});
    return o;
}

allocator::Offer charging(domain::StationId station) {
    allocator::Offer o;
    o.type = domain::TaskType::kCharging;
    o.goals.push_back({station, std::nullopt, {0, 0}, {}});
    return o;
}

const Time t0 = Time{} + 100s;

TEST(ClaimReservations, InFlightOffersAreExcludedFromEveryDecision) {
    ClaimReservations r(2000ms);
    r.reserve(execute({1, 2}), t0);
    r.reserve(gather(7), t0);
    r.reserve(charging(3), t0);
    allocator::AllocateOptions o;
    r.exclude_reserved(o, /*snapshot_loaded=*/t0 + 500ms, t0 + 500ms);
    EXPECT_EQ(o.excluded_tasks, (std::unordered_set<domain::TaskId>{1, 2}));
    EXPECT_EQ(o.excluded_doors, (std::unordered_set<domain::DoorId>{7}));
    EXPECT_EQ(o.excluded_stations, (std::unordered_set<domain::StationId>{3}));
}

TEST(ClaimReservations, SettledOffersAreExcludedOnlyFromOlderSnapshots) {
    ClaimReservations r(2000ms);
    const auto offer = execute({5});
    r.reserve(offer, t0);
    r.settle(offer, t0 + 10ms);  // claimed
    allocator::AllocateOptions stale;
    r.exclude_reserved(stale, /*snapshot_loaded=*/t0 + 5ms, t0 + 20ms);
    EXPECT_TRUE(stale.excluded_tasks.contains(5));
    allocator::AllocateOptions fresh;  // loaded after the commit: the database knows
    r.exclude_reserved(fresh, t0 + 15ms, t0 + 20ms);
    EXPECT_FALSE(fresh.excluded_tasks.contains(5));
}

TEST(ClaimReservations, ConflictsAgreesWithTheExclusions) {
    // A decision made without the lock is checked afterwards: whatever exclude_reserved would
    // have left out conflicts, anything else does not.
    ClaimReservations r(2000ms);
    r.reserve(execute({1}), t0);
    const auto settled = execute({2});
    r.reserve(settled, t0);
    r.settle(settled, t0 + 10ms);
    r.reserve(gather(7), t0);
    r.reserve(charging(3), t0);
    const auto before = t0 + 5ms;  // snapshot loaded before task 2's claim settled
    const auto after = t0 + 15ms;
    EXPECT_TRUE(r.conflicts(execute({9, 1}), after, t0 + 20ms));  // in flight: any snapshot
    EXPECT_TRUE(r.conflicts(execute({2}), before, t0 + 20ms));
    EXPECT_FALSE(r.conflicts(execute({2}), after, t0 + 20ms));  // the snapshot knows
    EXPECT_TRUE(r.conflicts(gather(7), after, t0 + 20ms));
    EXPECT_FALSE(r.conflicts(gather(8), after, t0 + 20ms));
    EXPECT_TRUE(r.conflicts(charging(3), after, t0 + 20ms));
    EXPECT_FALSE(r.conflicts(charging(4), after, t0 + 20ms));
    EXPECT_FALSE(r.conflicts(execute({3, 7}), after, t0 + 20ms));  // ids of other kinds
    EXPECT_FALSE(r.conflicts(execute({1}), after, t0 + 2001ms));   // past the hold
    for (const auto& offer : {execute({1}), execute({2}), gather(7), charging(4)}) {
        allocator::AllocateOptions o;
        r.exclude_reserved(o, before, t0 + 20ms);
        const bool excluded = offer.type == domain::TaskType::kExecute
                                  ? o.excluded_tasks.contains(offer.task_ids.front())
                              : offer.type == domain::TaskType::kGatherEnvironmentInfo
                                  ? o.excluded_doors.contains(7)
                                  : o.excluded_stations.contains(4);
        EXPECT_EQ(r.conflicts(offer, before, t0 + 20ms), excluded);
    }
}

TEST(ClaimReservations, ReleasedRunnerUpsAreOfferedAgainAtOnce) {
    ClaimReservations r(2000ms);
    const auto runner_up = execute({8});
    r.reserve(runner_up, t0);
    r.release(runner_up);
    allocator::AllocateOptions o;
    r.exclude_reserved(o, t0, t0 + 1ms);
    EXPECT_TRUE(o.excluded_tasks.empty());
    EXPECT_EQ(r.size(), 0u);
}

TEST(ClaimReservations, EntriesAreForgottenAfterTheirHold) {
    ClaimReservations r(2000ms);
    const auto settled = execute({1});
    r.reserve(settled, t0);
    r.settle(settled, t0 + 100ms);
    r.reserve(gather(2), t0);  // never settles (its request failed)
    allocator::AllocateOptions o;
    r.exclude_reserved(o, t0, t0 + 1999ms);
    EXPECT_EQ(r.size(), 2u);
    r.exclude_reserved(o, t0, t0 + 2000ms);  // the unsettled gather reservation expires
    EXPECT_EQ(r.size(), 1u);
    allocator::AllocateOptions late;
    r.exclude_reserved(late, t0, t0 + 2100ms);  // and the settled one 2 s after settling
    EXPECT_EQ(r.size(), 0u);
    EXPECT_TRUE(late.excluded_tasks.empty());
}

}  // namespace
}  // namespace roomwise::services
