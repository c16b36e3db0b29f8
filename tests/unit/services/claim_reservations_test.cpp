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
