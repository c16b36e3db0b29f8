#pragma once

// The contract every services::TaskStore keeps (docs/architecture.md "Ports"). Included by one
// test file per implementation, which instantiates the suite with a Backend:
//   struct Backend {
//       /// A fresh, empty store over `building` (doors unused, stations Free).
//       std::unique_ptr<services::TaskStore> make(const domain::Building& building);
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Memory, TaskStoreContract, ::testing::Types<Backend>);

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "domain/building.hpp"
#include "services/ports/task_store.hpp"

namespace roomwise::contract {

/// Two rooms with a door each and one charging station.
inline domain::Building contract_building() {
    domain::Building b;
    b.name = "contract";
    b.rooms = {{1, "office", "office", 0, 5, 0, 5}, {2, "meeting", "meeting", 10, 15, 0, 5}};
    b.doors = {{1, "office door", {2.5, 5.5}, 1, 0.8}, {2, "meeting door", {12.5, 5.5}, 2, 0.3}};
    b.stations = {{1, "station 1", {7.5, 8.0}}};
    return b;
}

/// 2020-06-01 09:00:00 UTC plus `s` seconds.
inline domain::Timestamp at(double s = 0.0) {
    using namespace std::chrono;
    return time_point_cast<domain::Duration>(sys_days{year{2020} / June / 1} + hours{9} +
                                             duration_cast<microseconds>(duration<double>(s)));
}

template <class Backend>
class TaskStoreContract : public ::testing::Test {
protected:
    void SetUp() override { store_ = backend_.make(contract_building()); }

    services::TaskStore& store() { return *store_; }

    domain::Task create(int priority = 3, std::optional<domain::TaskId> dep = std::nullopt,
                        double t = 0, std::optional<domain::Timestamp> earliest = std::nullopt) {
        services::NewExecuteTask n{{1.0, 2.0}, 1, priority, earliest, dep, "deliver"};
        auto task = store().create_execute_task(n, at(t));
        EXPECT_TRUE(task.ok()) << task.status();
        return task.ok() ? *task : domain::Task{};
    }
    std::vector<domain::Task> claim(const std::string& robot, std::vector<domain::TaskId> ids,
                                    double t = 0, std::chrono::seconds lease = kLease) {
        auto r = store().claim_execute(robot, ids, at(t), lease);
        EXPECT_TRUE(r.ok()) << r.status();
        return r.ok() ? *r : std::vector<domain::Task>{};
    }
    domain::Task reread(domain::TaskId id) {
        auto r = store().get(id);
        EXPECT_TRUE(r.ok()) << r.status();
        return r.ok() ? *r : domain::Task{};
    }
    static const domain::DoorState* door(const domain::AllocationSnapshot& s, domain::DoorId id) {
        for (const auto& d : s.doors) {
            if (d.door.id == id) return &d;
        }
        return nullptr;
    }

    static constexpr std::chrono::seconds kLease{60};
    Backend backend_;
    std::unique_ptr<services::TaskStore> store_;
};

TYPED_TEST_SUITE_P(TaskStoreContract);

using domain::TaskStatus;
using domain::TaskType;
using services::TaskOutcome;
using namespace std::chrono_literals;

TYPED_TEST_P(TaskStoreContract, CreateGetAndUnknownIds) {
    const auto t = this->create(4);
    EXPECT_GT(t.id, 0);
    EXPECT_EQ(t.type, TaskType::kExecute);
    EXPECT_EQ(t.status, TaskStatus::kPending);
    EXPECT_EQ(t.priority, 4);
    EXPECT_EQ(t.target_room, 1);
    EXPECT_EQ(t.created_at, at());
    EXPECT_EQ(t.attempt_token, 0);
    const auto got = this->reread(t.id);
    EXPECT_EQ(got.description, "deliver");
    EXPECT_DOUBLE_EQ(got.target.y_m, 2.0);
    EXPECT_TRUE(absl::IsNotFound(this->store().get(t.id + 1000).status()));
    EXPECT_TRUE(absl::IsNotFound(this->store().cancel(t.id + 1000, at()).status()));
    EXPECT_TRUE(absl::IsNotFound(
        this->store().record_result(t.id + 1000, 1, TaskOutcome::kSucceeded, "", at()).status()));
}

TYPED_TEST_P(TaskStoreContract, BadInputIsRejected) {
    auto& s = this->store();
    for (int p : {1, 5}) {
        EXPECT_TRUE(absl::IsInvalidArgument(
            s.create_execute_task({{1, 1}, std::nullopt, p, {}, {}, ""}, at()).status()))
            << p;
    }
    EXPECT_TRUE(absl::IsInvalidArgument(
        s.create_execute_task({{std::nan(""), 1}, std::nullopt, 3, {}, {}, ""}, at()).status()));
    EXPECT_TRUE(absl::IsNotFound(
        s.create_execute_task({{1, 1}, std::nullopt, 3, {}, 4242, ""}, at()).status()));
    auto gather = s.create_and_claim_gather("r1", 1, at(), 60s);
    ASSERT_TRUE(gather.ok()) << gather.status();
    EXPECT_TRUE(absl::IsInvalidArgument(
        s.create_execute_task({{1, 1}, std::nullopt, 3, {}, gather->id, ""}, at()).status()));
    EXPECT_TRUE(absl::IsInvalidArgument(
        s.create_chain(std::span<const services::NewExecuteTask>{}, at()).status()));
    EXPECT_TRUE(absl::IsInvalidArgument(s.claim_execute("r1", {}, at(), 60s).status()));
    const auto t = this->create();
    const std::vector<domain::TaskId> one{t.id};
    const std::vector<domain::TaskId> twice{t.id, t.id};
    EXPECT_TRUE(absl::IsInvalidArgument(s.claim_execute("", one, at(), 60s).status()));
    EXPECT_TRUE(absl::IsInvalidArgument(s.claim_execute("r1", twice, at(), 60s).status()));
    EXPECT_TRUE(absl::IsInvalidArgument(s.create_and_claim_gather("", 2, at(), 60s).status()));
    EXPECT_TRUE(absl::IsInvalidArgument(s.create_and_claim_charging("", 1, at(), 60s).status()));
    EXPECT_EQ(this->reread(t.id).status, TaskStatus::kPending);
}

TYPED_TEST_P(TaskStoreContract, AChainLinksEachToThePreviousAllOrNothing) {
    const auto first = this->create();
    std::vector<services::NewExecuteTask> chain{{{1, 1}, 1, 2, {}, first.id, "a"},
                                                {{2, 2}, 2, 3, {}, 999999, "b"},
                                                {{3, 3}, std::nullopt, 4, {}, {}, "c"}};
    auto stored = this->store().create_chain(chain, at(1));
    ASSERT_TRUE(stored.ok()) << stored.status();
    ASSERT_EQ(stored->size(), 3u);
    EXPECT_EQ((*stored)[0].dependency, first.id);
    EXPECT_EQ((*stored)[1].dependency, (*stored)[0].id);  // its own dependency is ignored
    EXPECT_EQ((*stored)[2].dependency, (*stored)[1].id);
    EXPECT_EQ((*stored)[2].target_room, std::nullopt);

    // A bad task anywhere stores none of them.
    chain[2].priority = 9;
    EXPECT_TRUE(absl::IsInvalidArgument(this->store().create_chain(chain, at(2)).status()));
    EXPECT_EQ(this->store().load_snapshot().pending_execute.size(), 4u);
}

TYPED_TEST_P(TaskStoreContract, SnapshotHoldsPendingTasksPrerequisitesDoorsStations) {
    const auto a = this->create(3, std::nullopt, 5);
    const auto b = this->create(3, a.id, 1);  // older than its prerequisite
    const auto c = this->create(3, std::nullopt, 1);
    const auto done = this->create(3, std::nullopt, 0);
    const auto d = this->create(3, done.id, 2);
    const auto claimed = this->claim("r1", {done.id});
    ASSERT_TRUE(this->store()
                    .record_result(done.id, claimed.front().attempt_token, TaskOutcome::kSucceeded,
                                   "", at(3))
                    .ok());
    this->claim("r2", {c.id});
    const auto s = this->store().load_snapshot();
    std::vector<domain::TaskId> pending;
    for (const auto& t : s.pending_execute) pending.push_back(t.id);
    EXPECT_EQ(pending, (std::vector<domain::TaskId>{b.id, d.id, a.id}));  // (created_at, id)
    EXPECT_EQ(s.unfinished_ids, (std::vector<domain::TaskId>{a.id}));
    ASSERT_EQ(s.doors.size(), 2u);
    EXPECT_EQ(s.doors[0].door.id, 1);
    EXPECT_EQ(s.doors[1].door.id, 2);
    EXPECT_FALSE(s.doors[0].is_used);
    ASSERT_EQ(s.stations.size(), 1u);
    EXPECT_EQ(s.stations[0].status, domain::StationStatus::kFree);
}

TYPED_TEST_P(TaskStoreContract, AClaimIsAllOrNothingAndALostRaceIsAborted) {
    const auto a = this->create(), b = this->create(), c = this->create();
    const auto won = this->claim("r1", {a.id, b.id}, 10);
    ASSERT_EQ(won.size(), 2u);
    EXPECT_EQ(won[0].id, a.id);
    EXPECT_EQ(won[1].id, b.id);
    EXPECT_EQ(won[0].status, TaskStatus::kRunning);
    EXPECT_EQ(won[0].robot_id, "r1");
    EXPECT_EQ(won[0].start_time, at(10));
    const std::vector<domain::TaskId> overlap{c.id, b.id};
    const auto lost = this->store().claim_execute("r2", overlap, at(11), 60s);
    EXPECT_TRUE(services::is_lost_race(lost.status())) << lost.status();
    EXPECT_EQ(this->reread(c.id).status, TaskStatus::kPending);  // nothing changed
    EXPECT_EQ(this->reread(c.id).robot_id, std::nullopt);
    EXPECT_EQ(this->reread(b.id).robot_id, "r1");
    // Unknown ids and non-execute tasks are not pending execute tasks either.
    const std::vector<domain::TaskId> unknown{c.id, c.id + 1000};
    EXPECT_TRUE(
        services::is_lost_race(this->store().claim_execute("r2", unknown, at(11), 60s).status()));
}

TYPED_TEST_P(TaskStoreContract, AChainIsOneAttemptTokenAndEveryClaimAFreshOne) {
    const auto a = this->create(), b = this->create(), c = this->create();
    const auto chain = this->claim("r1", {b.id, a.id});
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(chain[0].id, b.id);  // in the order asked
    EXPECT_EQ(chain[0].attempt_token, chain[1].attempt_token);
    EXPECT_NE(chain[0].attempt_token, 0);
    const auto other = this->claim("r2", {c.id});
    EXPECT_NE(other.front().attempt_token, chain[0].attempt_token);
    auto gather = this->store().create_and_claim_gather("r3", 1, at(), 60s);
    ASSERT_TRUE(gather.ok());
    EXPECT_NE(gather->attempt_token, chain[0].attempt_token);
    EXPECT_NE(gather->attempt_token, other.front().attempt_token);
    // One result per task with the shared token.
    for (const auto& t : chain) {
        auto r =
            this->store().record_result(t.id, t.attempt_token, TaskOutcome::kSucceeded, "", at(5));
        ASSERT_TRUE(r.ok()) << r.status();
        EXPECT_EQ(r->status, TaskStatus::kRanToCompletion);
        EXPECT_EQ(r->finish_time, at(5));
    }
}

TYPED_TEST_P(TaskStoreContract, ConcurrentClaimsNeverHandOutATaskTwice) {
    std::vector<domain::TaskId> ids;
    for (int i = 0; i < 20; ++i) ids.push_back(this->create().id);
    std::mutex mu;
    std::map<domain::TaskId, std::string> owner;
    std::atomic<int> lost{0};
    std::vector<std::thread> threads;
    for (int r = 0; r < 6; ++r) {
        threads.emplace_back([&, r] {
            const std::string robot = "r" + std::to_string(r);
            for (std::size_t i = 0; i + 1 < ids.size(); ++i) {
                const std::vector<domain::TaskId> pair{ids[(i + r) % ids.size()],
                                                       ids[(i + r + 1) % ids.size()]};
                auto got = this->store().claim_execute(robot, pair, at(), 60s);
                if (!got.ok()) {
                    EXPECT_TRUE(services::is_lost_race(got.status())) << got.status();
                    ++lost;
                    continue;
                }
                std::lock_guard lock(mu);
                for (const auto& t : *got) {
                    EXPECT_TRUE(owner.emplace(t.id, robot).second) << "task " << t.id;
                }
            }
        });
    }
    for (auto& t : threads) t.join();
    EXPECT_GT(lost.load(), 0);
    for (const auto& [id, robot] : owner) EXPECT_EQ(this->reread(id).robot_id, robot);
}

TYPED_TEST_P(TaskStoreContract, GatherAndChargingClaimTheirTarget) {
    auto& s = this->store();
    auto g = s.create_and_claim_gather("r1", 2, at(1), 60s);
    ASSERT_TRUE(g.ok()) << g.status();
    EXPECT_EQ(g->type, TaskType::kGatherEnvironmentInfo);
    EXPECT_EQ(g->status, TaskStatus::kRunning);
    EXPECT_EQ(g->priority, domain::kGatherPriority);
    EXPECT_EQ(g->target_id, 2);
    EXPECT_DOUBLE_EQ(g->target.x_m, 12.5);
    EXPECT_EQ(g->target_room, std::nullopt);
    EXPECT_EQ(g->robot_id, "r1");
    EXPECT_TRUE(this->door(s.load_snapshot(), 2)->is_used);
    EXPECT_TRUE(services::is_lost_race(s.create_and_claim_gather("r2", 2, at(2), 60s).status()));
    EXPECT_TRUE(absl::IsNotFound(s.create_and_claim_gather("r2", 77, at(2), 60s).status()));

    auto c = s.create_and_claim_charging("r1", 1, at(1), 60s);
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(c->type, TaskType::kCharging);
    EXPECT_EQ(c->priority, domain::kChargingPriority);
    EXPECT_DOUBLE_EQ(c->target.y_m, 8.0);
    const auto stations = s.load_snapshot().stations;
    EXPECT_EQ(stations[0].status, domain::StationStatus::kReserved);
    EXPECT_EQ(stations[0].robot_id, "r1");
    EXPECT_TRUE(services::is_lost_race(s.create_and_claim_charging("r2", 1, at(2), 60s).status()));
    EXPECT_TRUE(absl::IsNotFound(s.create_and_claim_charging("r2", 77, at(2), 60s).status()));

    // A result frees what the task held, whatever the outcome.
    ASSERT_TRUE(s.record_result(g->id, g->attempt_token, TaskOutcome::kSucceeded, "", at(3)).ok());
    EXPECT_FALSE(this->door(s.load_snapshot(), 2)->is_used);
    auto failed = s.record_result(c->id, c->attempt_token, TaskOutcome::kFailed, "blocked", at(3));
    ASSERT_TRUE(failed.ok());
    EXPECT_EQ(failed->status, TaskStatus::kError);  // not requeued: only execute tasks are
    EXPECT_EQ(failed->last_error, "blocked");
    EXPECT_EQ(failed->attempts, 1);
    EXPECT_EQ(s.load_snapshot().stations[0].status, domain::StationStatus::kFree);
    EXPECT_EQ(s.load_snapshot().stations[0].robot_id, std::nullopt);
    auto again = s.create_and_claim_gather("r2", 2, at(4), 60s);
    ASSERT_TRUE(again.ok());
    auto canceled =
        s.record_result(again->id, again->attempt_token, TaskOutcome::kCanceled, "user", at(5));
    ASSERT_TRUE(canceled.ok());
    EXPECT_EQ(canceled->status, TaskStatus::kCanceled);
    EXPECT_FALSE(this->door(s.load_snapshot(), 2)->is_used);
}

TYPED_TEST_P(TaskStoreContract, StaleAndDuplicateResultsAreFailedPrecondition) {
    const auto t = this->create();
    const auto first = this->claim("r1", {t.id}).front();
    EXPECT_TRUE(absl::IsFailedPrecondition(
        this->store()
            .record_result(t.id, first.attempt_token + 1, TaskOutcome::kSucceeded, "", at(1))
            .status()));
    // A failed attempt requeues; the next claim has a new token and the old one is stale.
    ASSERT_TRUE(
        this->store()
            .record_result(t.id, first.attempt_token, TaskOutcome::kFailed, "door closed", at(1))
            .ok());
    const auto second = this->claim("r2", {t.id}, 2).front();
    EXPECT_NE(second.attempt_token, first.attempt_token);
    EXPECT_TRUE(absl::IsFailedPrecondition(
        this->store()
            .record_result(t.id, first.attempt_token, TaskOutcome::kSucceeded, "", at(3))
            .status()));
    ASSERT_TRUE(this->store()
                    .record_result(t.id, second.attempt_token, TaskOutcome::kSucceeded, "", at(3))
                    .ok());
    EXPECT_TRUE(absl::IsFailedPrecondition(
        this->store()
            .record_result(t.id, second.attempt_token, TaskOutcome::kSucceeded, "", at(4))
            .status()));  // a duplicate
    EXPECT_EQ(this->reread(t.id).status, TaskStatus::kRanToCompletion);
    EXPECT_EQ(this->reread(t.id).finish_time, at(3));
}

TYPED_TEST_P(TaskStoreContract, AFailedExecuteTaskIsRequeuedWithBackOff) {
    const auto t = this->create();
    // 30 s x 2^attempts before the failure, capped at 30 min.
    const std::vector<double> backoff_s{30, 60, 120, 240, 480, 960, 1800, 1800};
    double now = 0;
    for (std::size_t i = 0; i < backoff_s.size(); ++i) {
        const auto claimed = this->claim("r1", {t.id}, now).front();
        auto r = this->store().record_result(t.id, claimed.attempt_token, TaskOutcome::kFailed,
                                             "closed " + std::to_string(i), at(now + 1));
        ASSERT_TRUE(r.ok()) << r.status();
        EXPECT_EQ(r->status, TaskStatus::kPending);
        EXPECT_EQ(r->attempts, static_cast<int>(i + 1));
        EXPECT_EQ(r->last_error, "closed " + std::to_string(i));
        EXPECT_EQ(r->robot_id, std::nullopt);
        EXPECT_EQ(r->start_time, std::nullopt);
        EXPECT_EQ(r->earliest_start, at(now + 1 + backoff_s[i])) << "failure " << i;
        now += 1;
    }
    // A later earliest_start the user asked for is kept.
    const auto late = this->create(3, std::nullopt, 0, at(100000));
    const auto claimed = this->claim("r1", {late.id}).front();
    auto r = this->store().record_result(late.id, claimed.attempt_token, TaskOutcome::kFailed, "x",
                                         at(1));
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->earliest_start, at(100000));
}

TYPED_TEST_P(TaskStoreContract, ExpiredLeasesAreRequeuedOrEnded) {
    auto& s = this->store();
    const auto a = this->create(), b = this->create();
    const auto ta = this->claim("r1", {a.id}, 0, 60s).front();
    const auto tb = this->claim("r2", {b.id}, 0, 60s).front();
    auto g = s.create_and_claim_gather("r3", 1, at(), 60s);
    auto c = s.create_and_claim_charging("r3", 1, at(), 60s);
    ASSERT_TRUE(g.ok() && c.ok());
    // Not yet: the lease ends at 60 s and only a lease that ended before `now` expires.
    EXPECT_EQ(*s.requeue_expired_leases(at(60)), 0);
    // r2 renews until 200 s.
    EXPECT_EQ(*s.renew_lease("r2", at(200)), 1);
    EXPECT_EQ(*s.renew_lease("nobody", at(200)), 0);
    EXPECT_EQ(*s.requeue_expired_leases(at(61)), 3);
    const auto ra = this->reread(a.id);
    EXPECT_EQ(ra.status, TaskStatus::kPending);
    EXPECT_EQ(ra.attempts, 1);
    EXPECT_EQ(ra.last_error, "lease expired (robot r1)");
    EXPECT_EQ(ra.earliest_start, at(61 + 30));
    EXPECT_EQ(this->reread(g->id).status, TaskStatus::kError);
    EXPECT_EQ(this->reread(c->id).status, TaskStatus::kError);
    const auto snap = s.load_snapshot();
    EXPECT_FALSE(this->door(snap, 1)->is_used);
    EXPECT_EQ(snap.stations[0].status, domain::StationStatus::kFree);
    EXPECT_EQ(this->reread(b.id).status, TaskStatus::kRunning);
    // The robot that lost its lease reports late: stale.
    EXPECT_TRUE(absl::IsFailedPrecondition(
        s.record_result(a.id, ta.attempt_token, TaskOutcome::kSucceeded, "", at(70)).status()));
    EXPECT_EQ(*s.requeue_expired_leases(at(201)), 1);
    EXPECT_EQ(this->reread(b.id).status, TaskStatus::kPending);
    EXPECT_TRUE(absl::IsFailedPrecondition(
        s.record_result(b.id, tb.attempt_token, TaskOutcome::kSucceeded, "", at(202)).status()));
}

TYPED_TEST_P(TaskStoreContract, CancelPendingRunningAndFinished) {
    auto& s = this->store();
    const auto pending = this->create(), running = this->create();
    auto p = s.cancel(pending.id, at(1));
    ASSERT_TRUE(p.ok()) << p.status();
    EXPECT_EQ(p->task.status, TaskStatus::kCanceled);
    EXPECT_EQ(p->task.finish_time, at(1));
    EXPECT_EQ(p->notify_robot, std::nullopt);
    EXPECT_TRUE(absl::IsFailedPrecondition(s.cancel(pending.id, at(2)).status()));

    const auto claimed = this->claim("r1", {running.id}).front();
    auto r = s.cancel(running.id, at(2));
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->task.status, TaskStatus::kCanceled);
    EXPECT_EQ(r->notify_robot, "r1");
    EXPECT_NE(r->task.attempt_token, claimed.attempt_token);  // the robot's result is stale
    EXPECT_TRUE(absl::IsFailedPrecondition(
        s.record_result(running.id, claimed.attempt_token, TaskOutcome::kSucceeded, "", at(3))
            .status()));
    EXPECT_EQ(*s.requeue_expired_leases(at(1000)), 0);  // no lease left behind

    auto g = s.create_and_claim_gather("r2", 1, at(3), 60s);
    ASSERT_TRUE(g.ok());
    auto cg = s.cancel(g->id, at(4));
    ASSERT_TRUE(cg.ok());
    EXPECT_EQ(cg->notify_robot, "r2");
    EXPECT_FALSE(this->door(s.load_snapshot(), 1)->is_used);
    auto c = s.create_and_claim_charging("r2", 1, at(3), 60s);
    ASSERT_TRUE(c.ok());
    ASSERT_TRUE(s.cancel(c->id, at(4)).ok());
    EXPECT_EQ(s.load_snapshot().stations[0].status, domain::StationStatus::kFree);
}

TYPED_TEST_P(TaskStoreContract, CancelingAPrerequisiteCancelsTheRestOfItsChain) {
    auto& s = this->store();
    const auto a = this->create();
    const auto b = this->create(3, a.id);
    const auto c = this->create(3, b.id);
    const auto d = this->create(3, c.id);
    const auto other = this->create();
    // b finished, c is running (claimed with a chain of its own), d pending.
    const auto ran_b = this->claim("r1", {b.id}).front();
    ASSERT_TRUE(
        s.record_result(b.id, ran_b.attempt_token, TaskOutcome::kSucceeded, "", at(1)).ok());
    const auto ran_c = this->claim("r2", {c.id}).front();
    auto r = s.cancel(a.id, at(2));
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->task.status, TaskStatus::kCanceled);
    ASSERT_EQ(r->dependents.size(), 2u);  // through the finished b
    EXPECT_EQ(r->dependents[0].id, c.id);
    EXPECT_EQ(r->dependents[1].id, d.id);
    const std::string why =
        "canceled: its prerequisite task " + std::to_string(a.id) + " was canceled";
    for (const auto& dep : r->dependents) {
        EXPECT_EQ(dep.status, TaskStatus::kCanceled);
        EXPECT_EQ(dep.finish_time, at(2));
        EXPECT_EQ(dep.last_error, why);
    }
    EXPECT_NE(r->dependents[0].attempt_token, ran_c.attempt_token);
    EXPECT_EQ(r->notify_robot, "r2");  // a was pending; c's robot is told
    EXPECT_EQ(r->notify_task_ids, (std::vector<domain::TaskId>{c.id}));
    EXPECT_EQ(this->reread(b.id).status, TaskStatus::kRanToCompletion);
    EXPECT_EQ(this->reread(other.id).status, TaskStatus::kPending);
    EXPECT_TRUE(absl::IsFailedPrecondition(
        s.record_result(c.id, ran_c.attempt_token, TaskOutcome::kSucceeded, "", at(3)).status()));
    EXPECT_EQ(*s.requeue_expired_leases(at(1000)), 0);

    // A running task's own robot comes first, with the dependents it runs.
    const auto x = this->create(), y = this->create(3, x.id), z = this->create(3, y.id);
    const auto chain = this->claim("r3", {x.id, y.id});
    this->claim("r4", {z.id});
    auto rx = s.cancel(x.id, at(4));
    ASSERT_TRUE(rx.ok());
    EXPECT_EQ(rx->notify_robot, "r3");
    EXPECT_EQ(rx->notify_task_ids, (std::vector<domain::TaskId>{x.id, y.id}));
    EXPECT_EQ(rx->dependents.size(), 2u);
    EXPECT_EQ(this->reread(z.id).status, TaskStatus::kCanceled);
}

TYPED_TEST_P(TaskStoreContract, OdometryIsSummedAndAStaleResultAddsNothing) {
    auto& s = this->store();
    const auto t = this->create();
    const auto first = this->claim("r1", {t.id}).front();
    ASSERT_TRUE(s.record_result(t.id, first.attempt_token, TaskOutcome::kFailed, "x", at(1),
                                domain::TaskOdometry{10.0, 1.0, 20.0})
                    .ok());
    EXPECT_TRUE(absl::IsFailedPrecondition(
        s.record_result(t.id, first.attempt_token, TaskOutcome::kSucceeded, "", at(1),
                        domain::TaskOdometry{100.0, 100.0, 100.0})
            .status()));
    const auto second = this->claim("r1", {t.id}, 2).front();
    auto r = s.record_result(t.id, second.attempt_token, TaskOutcome::kSucceeded, "", at(3),
                             domain::TaskOdometry{5.0, 0.5, 10.0});
    ASSERT_TRUE(r.ok());
    const auto got = this->reread(t.id);
    ASSERT_TRUE(got.odometry.has_value());
    EXPECT_DOUBLE_EQ(got.odometry->distance_m, 15.0);
    EXPECT_DOUBLE_EQ(got.odometry->energy_pct, 1.5);
    EXPECT_DOUBLE_EQ(got.odometry->drive_s, 30.0);
}

TYPED_TEST_P(TaskStoreContract, EveryWriteThatCanChangeTheSnapshotIsCounted) {
    auto& s = this->store();
    auto n = s.changes();
    const auto expect_counted = [&](const char* what) {
        EXPECT_EQ(s.changes(), n + 1) << what;
        n = s.changes();
    };
    const auto t = this->create();
    expect_counted("create");
    const auto claimed = this->claim("r1", {t.id});
    expect_counted("claim");
    EXPECT_TRUE(services::is_lost_race(
        s.claim_execute("r2", std::vector<domain::TaskId>{t.id}, at(), 60s).status()));
    expect_counted("lost claim");
    EXPECT_EQ(*s.renew_lease("r1", at(500)), 1);
    EXPECT_EQ(s.changes(), n) << "renew_lease";
    EXPECT_EQ(*s.requeue_expired_leases(at(1)), 0);
    EXPECT_EQ(s.changes(), n) << "requeue without expiry";
    EXPECT_EQ(*s.requeue_expired_leases(at(501)), 1);
    expect_counted("requeue");
    ASSERT_TRUE(s.create_and_claim_gather("r1", 1, at(), 60s).ok());
    expect_counted("gather");
    ASSERT_TRUE(s.create_and_claim_charging("r1", 1, at(), 60s).ok());
    expect_counted("charging");
    EXPECT_FALSE(
        s.record_result(t.id, claimed.front().attempt_token, TaskOutcome::kSucceeded, "", at(600))
            .ok());
    expect_counted("stale result");
    ASSERT_TRUE(s.cancel(t.id, at(601)).ok());
    expect_counted("cancel");
}

TYPED_TEST_P(TaskStoreContract, RunningTasksAreTheRobotsRunningOnesInCreationOrder) {
    auto& s = this->store();
    const auto a = this->create(3, std::nullopt, 0);
    const auto b = this->create(3, std::nullopt, 1);
    const auto other = this->create(3, std::nullopt, 2);
    const auto pending = this->create(3, std::nullopt, 3);
    this->claim("r1", {a.id, b.id}, 5);
    this->claim("r2", {other.id}, 5);
    auto g = s.create_and_claim_gather("r1", 1, at(6), 60s);
    ASSERT_TRUE(g.ok()) << g.status();
    auto held = s.running_tasks("r1");
    ASSERT_TRUE(held.ok()) << held.status();
    std::vector<domain::TaskId> ids;
    for (const auto& t : *held) {
        EXPECT_EQ(t.status, TaskStatus::kRunning);
        EXPECT_EQ(t.robot_id, "r1");
        ids.push_back(t.id);
    }
    EXPECT_EQ(ids, (std::vector<domain::TaskId>{a.id, b.id, g->id}));
    // A finished task is no longer held; a robot holding nothing gets an empty list.
    ASSERT_TRUE(s.record_result(a.id, held->front().attempt_token, TaskOutcome::kSucceeded, "",
                                at(7))
                    .ok());
    held = s.running_tasks("r1");
    ASSERT_TRUE(held.ok());
    EXPECT_EQ(held->size(), 2U);
    auto none = s.running_tasks("r3");
    ASSERT_TRUE(none.ok());
    EXPECT_TRUE(none->empty());
    (void)pending;
}

TYPED_TEST_P(TaskStoreContract, ListWalksEveryTaskOnceInCreationOrderAndFilters) {
    auto& s = this->store();
    // Created out of id order: b is older than a.
    const auto a = this->create(3, std::nullopt, 10);
    const auto b = this->create(3, std::nullopt, 5);
    const auto c = this->create(3, std::nullopt, 20);
    const auto d = this->create(3, std::nullopt, 20);  // same time as c: id decides
    this->claim("r1", {c.id}, 30);
    auto g = s.create_and_claim_gather("r2", 1, at(40), 60s);
    ASSERT_TRUE(g.ok()) << g.status();
    // A walk two at a time sees every task once, by (created_at, id), though a task is created
    // (later than all of them) in the middle of it.
    std::vector<domain::TaskId> seen;
    std::string token;
    bool created_meanwhile = false;
    for (int pages = 0; pages < 10; ++pages) {
        auto page = s.list({}, 2, token);
        ASSERT_TRUE(page.ok()) << page.status();
        EXPECT_LE(page->tasks.size(), 2U);
        for (const auto& t : page->tasks) seen.push_back(t.id);
        if (!created_meanwhile) {
            this->create(3, std::nullopt, 50);
            created_meanwhile = true;
        }
        token = page->next_page_token;
        if (token.empty()) break;
    }
    ASSERT_GE(seen.size(), 5U);
    EXPECT_EQ(std::vector<domain::TaskId>(seen.begin(), seen.begin() + 5),
              (std::vector<domain::TaskId>{b.id, a.id, c.id, d.id, g->id}));
    EXPECT_EQ(std::set<domain::TaskId>(seen.begin(), seen.end()).size(), seen.size());
    const auto ids = [&](const services::TaskFilter& f) {
        std::vector<domain::TaskId> out;
        auto page = s.list(f, 0, "");
        EXPECT_TRUE(page.ok()) << page.status();
        if (page.ok()) {
            EXPECT_TRUE(page->next_page_token.empty());
            for (const auto& t : page->tasks) out.push_back(t.id);
        }
        return out;
    };
    services::TaskFilter running;
    running.status = TaskStatus::kRunning;
    EXPECT_EQ(ids(running), (std::vector<domain::TaskId>{c.id, g->id}));
    services::TaskFilter gathers;
    gathers.type = TaskType::kGatherEnvironmentInfo;
    EXPECT_EQ(ids(gathers), (std::vector<domain::TaskId>{g->id}));
    services::TaskFilter r1;
    r1.robot_id = "r1";
    EXPECT_EQ(ids(r1), (std::vector<domain::TaskId>{c.id}));
    services::TaskFilter window;  // [10 s, 40 s)
    window.created_after = at(10);
    window.created_before = at(40);
    EXPECT_EQ(ids(window), (std::vector<domain::TaskId>{a.id, c.id, d.id}));
    EXPECT_TRUE(absl::IsInvalidArgument(s.list({}, -1, "").status()));
    EXPECT_TRUE(absl::IsInvalidArgument(s.list({}, 2, "not a token").status()));
}

TYPED_TEST_P(TaskStoreContract, ADeadlineIsStoredReturnedAndReachesTheSnapshot) {
    auto& s = this->store();
    services::NewExecuteTask n{{1.0, 2.0}, 1, 3, {}, {}, "by noon"};
    n.deadline = at(3 * 3600);
    auto with = s.create_execute_task(n, at());
    ASSERT_TRUE(with.ok()) << with.status();
    EXPECT_EQ(with->deadline, at(3 * 3600));
    const auto without = this->create();
    EXPECT_EQ(without.deadline, std::nullopt);
    EXPECT_EQ(this->reread(with->id).deadline, at(3 * 3600));

    // Every task of a chain keeps its own deadline.
    std::vector<services::NewExecuteTask> chain{{{1, 1}, 1, 2, {}, {}, "a"},
                                                {{2, 2}, 2, 2, {}, {}, "b"}};
    chain[0].deadline = at(600);
    chain[1].deadline = at(600);
    auto stored = s.create_chain(chain, at(1));
    ASSERT_TRUE(stored.ok()) << stored.status();
    EXPECT_EQ((*stored)[1].deadline, at(600));

    // The allocator sees it; a failed attempt keeps it; a claim and a result keep it.
    std::map<domain::TaskId, std::optional<domain::Timestamp>> seen;
    for (const auto& t : s.load_snapshot().pending_execute) seen[t.id] = t.deadline;
    EXPECT_EQ(seen.at(with->id), at(3 * 3600));
    EXPECT_EQ(seen.at(without.id), std::nullopt);
    EXPECT_EQ(seen.at((*stored)[0].id), at(600));
    const auto claimed = this->claim("r1", {with->id}, 2);
    ASSERT_EQ(claimed.size(), 1u);
    EXPECT_EQ(claimed.front().deadline, at(3 * 3600));
    auto failed = s.record_result(with->id, claimed.front().attempt_token, TaskOutcome::kFailed,
                                  "door closed", at(3));
    ASSERT_TRUE(failed.ok()) << failed.status();
    EXPECT_EQ(failed->deadline, at(3 * 3600));
}

REGISTER_TYPED_TEST_SUITE_P(
    TaskStoreContract, CreateGetAndUnknownIds, BadInputIsRejected,
    AChainLinksEachToThePreviousAllOrNothing, SnapshotHoldsPendingTasksPrerequisitesDoorsStations,
    AClaimIsAllOrNothingAndALostRaceIsAborted, AChainIsOneAttemptTokenAndEveryClaimAFreshOne,
    ConcurrentClaimsNeverHandOutATaskTwice, GatherAndChargingClaimTheirTarget,
    StaleAndDuplicateResultsAreFailedPrecondition, AFailedExecuteTaskIsRequeuedWithBackOff,
    ExpiredLeasesAreRequeuedOrEnded, CancelPendingRunningAndFinished,
    CancelingAPrerequisiteCancelsTheRestOfItsChain, OdometryIsSummedAndAStaleResultAddsNothing,
    EveryWriteThatCanChangeTheSnapshotIsCounted, RunningTasksAreTheRobotsRunningOnesInCreationOrder,
    ADeadlineIsStoredReturnedAndReachesTheSnapshot,
    ListWalksEveryTaskOnceInCreationOrderAndFilters);

}  // namespace roomwise::contract
