#include "memory/memory_task_store.hpp"

#include <algorithm>
#include <cstdint>

#include "task_store_contract.hpp"

namespace roomwise::contract {
namespace {

struct MemoryBackend {
    std::unique_ptr<services::TaskStore> make(const domain::Building& building) {
        return std::make_unique<memory::MemoryTaskStore>(building);
    }
};

INSTANTIATE_TYPED_TEST_SUITE_P(Memory, TaskStoreContract, ::testing::Types<MemoryBackend>);

// Beyond the contract: what only the in-memory store shows.
TEST(MemoryTaskStore, LeaseEndsAtClaimPlusLeaseAndFollowsRenewal) {
    memory::MemoryTaskStore store(contract_building());
    auto t = store.create_execute_task({{1, 1}, 1, 3, {}, {}, ""}, at());
    ASSERT_TRUE(t.ok());
    EXPECT_EQ(store.lease_expires_at(t->id), std::nullopt);
    ASSERT_TRUE(store
                    .claim_execute("r1", std::vector<domain::TaskId>{t->id}, at(10),
                                   std::chrono::seconds(120))
                    .ok());
    EXPECT_EQ(store.lease_expires_at(t->id), at(130));
    ASSERT_EQ(*store.renew_lease("r1", at(500)), 1);
    EXPECT_EQ(store.lease_expires_at(t->id), at(500));
    EXPECT_EQ(store.lease_expires_at(t->id + 1), std::nullopt);
}


TEST(MemoryTaskStore, SnapshotLeasesAndRunningTasksFollowEveryStatusChange) {
    // The store walks only its unfinished rows for the snapshot, the lease renewal, the requeue
    // and running_tasks. A random mix of every status change (create, chain, failed chain,
    // claim, gather, charging, success, failure, cancel, expiry) must leave each of them equal
    // to what a walk over every stored task (all_tasks) gives.
    memory::MemoryTaskStore store(contract_building());
    std::uint64_t lcg = 42;
    const auto pick = [&lcg](std::uint64_t n) {
        lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
        return (lcg >> 33) % n;
    };
    const std::vector<std::string> robots{"r1", "r2", "r3"};
    double t = 0;
    for (int step = 0; step < 1000; ++step) {
        t += 7;
        const auto all = store.all_tasks();
        std::vector<domain::Task> pending, running;
        for (const auto& task : all) {
            if (task.status == domain::TaskStatus::kPending) pending.push_back(task);
            if (task.status == domain::TaskStatus::kRunning) running.push_back(task);
        }
        const auto& robot = robots[pick(robots.size())];
        switch (pick(9)) {
            case 0:
            case 1:
                (void)store.create_execute_task({{1, 1}, 1, 3, {}, {}, ""}, at(t));
                break;
            case 2: {
                std::vector<services::NewExecuteTask> chain(1 + pick(3), {{2, 2}, 2, 3, {}, {}, ""});
                if (pick(4) == 0) chain.back().target_room = 99;  // fails: all or nothing
                (void)store.create_chain(chain, at(t));
                break;
            }
            case 3:
                if (!pending.empty()) {
                    const auto& p = pending[pick(pending.size())];
                    (void)store.claim_execute(robot, std::vector<domain::TaskId>{p.id}, at(t),
                                              std::chrono::seconds(60 + 60 * pick(3)));
                }
                break;
            case 4:
                if (pick(2) == 0) {
                    (void)store.create_and_claim_gather(robot, 1 + static_cast<int>(pick(2)), at(t),
                                                        std::chrono::seconds(60));
                } else {
                    (void)store.create_and_claim_charging(robot, 1, at(t), std::chrono::seconds(60));
                }
                break;
            case 5:
                if (!running.empty()) {
                    const auto& r = running[pick(running.size())];
                    const auto outcome = pick(2) == 0 ? services::TaskOutcome::kSucceeded
                                                      : services::TaskOutcome::kFailed;
                    (void)store.record_result(r.id, r.attempt_token, outcome, "done", at(t));
                }
                break;
            case 6:
                if (!all.empty()) (void)store.cancel(all[pick(all.size())].id, at(t));
                break;
            case 7:
                (void)store.requeue_expired_leases(at(t));
                break;
            default: {
                long want = 0;
                for (const auto& r : running) want += r.robot_id == robot ? 1 : 0;
                EXPECT_EQ(*store.renew_lease(robot, at(t + 90)), want) << "step " << step;
                break;
            }
        }
        // The snapshot's pending tasks are every pending execute task, by creation time and id.
        const auto after = store.all_tasks();
        std::vector<domain::TaskId> want_pending;
        std::vector<domain::Task> sorted = after;
        std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
            return a.created_at != b.created_at ? a.created_at < b.created_at : a.id < b.id;
        });
        for (const auto& task : sorted) {
            if (task.type == domain::TaskType::kExecute && task.status == domain::TaskStatus::kPending) {
                want_pending.push_back(task.id);
            }
        }
        std::vector<domain::TaskId> got_pending;
        for (const auto& task : store.load_snapshot().pending_execute) got_pending.push_back(task.id);
        ASSERT_EQ(got_pending, want_pending) << "step " << step;
        for (const auto& r : robots) {
            std::vector<domain::TaskId> want_running, got_running;
            for (const auto& task : after) {
                if (task.status == domain::TaskStatus::kRunning && task.robot_id == r) {
                    want_running.push_back(task.id);
                }
            }
            const auto held = store.running_tasks(r);
            ASSERT_TRUE(held.ok());
            for (const auto& task : *held) got_running.push_back(task.id);
            std::sort(got_running.begin(), got_running.end());
            ASSERT_EQ(got_running, want_running) << "step " << step << " robot " << r;
        }
    }
    EXPECT_GT(store.all_tasks().size(), 200U);
}

}  // namespace
}  // namespace roomwise::contract
