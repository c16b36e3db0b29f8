#include "db/task_repository.hpp"

#include <atomic>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "db/building_repository.hpp"
#include "db/environment_repository.hpp"
#include "db/errors.hpp"
#include "pg_fixture.hpp"

namespace roomwise::db::testing {
namespace {

using domain::TaskStatus;
using domain::TaskType;
using namespace std::chrono_literals;

class TaskRepositoryTest : public PgTest {
protected:
    void SetUp() override {
        PgTest::SetUp();
        ASSERT_TRUE(BuildingRepository(pool()).load_building(small_building()).ok());
    }
    domain::Task create(int priority = 3, std::optional<domain::TaskId> dep = std::nullopt,
                        double t = 0) {
        NewExecuteTask n{{1.0, 2.0}, 1, priority, std::nullopt, dep, "deliver"};
        auto task = repo.create_execute_task(n, at(t));
        EXPECT_TRUE(task.ok()) << task.status();
        return *task;
    }
    TaskRepository repo{pool()};
};

TEST_F(TaskRepositoryTest, CreateAndGet) {
    const auto t = create(4);
    EXPECT_GT(t.id, 0);
    EXPECT_EQ(t.type, TaskType::kExecute);
    EXPECT_EQ(t.status, TaskStatus::kPending);
    EXPECT_EQ(t.priority, 4);
    EXPECT_EQ(t.target_room, 1);
    EXPECT_EQ(t.created_at, at());
    EXPECT_GT(t.target_id, 0);
    auto got = repo.get(t.id);
    ASSERT_TRUE(got.ok());
    EXPECT_EQ(got->description, "deliver");
    EXPECT_DOUBLE_EQ(got->target.y_m, 2.0);
    EXPECT_TRUE(absl::IsNotFound(repo.get(12345).status()));
}

TEST_F(TaskRepositoryTest, PriorityRulesCheckedInCodeAndByTheDatabase) {
    for (int p : {1, 5}) {
        auto r = repo.create_execute_task({{1, 1}, std::nullopt, p, {}, {}, ""}, at());
        EXPECT_TRUE(absl::IsInvalidArgument(r.status())) << p;
    }
    // The CHECK constraint holds even for SQL that bypasses the repository.
    constexpr Statement kRawInsert{
        "raw_insert",
        "WITH p AS (INSERT INTO positions (x_m, y_m) VALUES (0, 0) RETURNING id),"
        " c AS (INSERT INTO custom_points (position_id) SELECT id FROM p RETURNING id)"
        " INSERT INTO tasks (type, priority, custom_point_id, target_x_m, target_y_m,"
        " created_at, updated_at) SELECT 'Execute', $1, c.id, 0, 0, now(), now() FROM c"};
    auto conn = pool().acquire();
    for (int p : {1, 5}) {
        try {
            conn->exec(kRawInsert, p);
            ADD_FAILURE() << "priority " << p << " accepted";
        } catch (const DatabaseError& e) {
            EXPECT_EQ(e.sqlstate(), "23514");
            EXPECT_NE(std::string(e.what()).find("tasks_priority_by_type"), std::string::npos);
            EXPECT_TRUE(absl::IsInvalidArgument(status_from(e)));
        }
    }
    EXPECT_NO_THROW(conn->exec(kRawInsert, 2));
}

TEST_F(TaskRepositoryTest, MissingDependencyIsNotFound) {
    auto r = repo.create_execute_task({{1, 1}, std::nullopt, 2, {}, 999, ""}, at());
    EXPECT_TRUE(absl::IsNotFound(r.status())) << r.status();
    EXPECT_NE(r.status().message().find("999"), std::string::npos);
    const auto first = create();
    EXPECT_EQ(create(2, first.id).dependency, first.id);
}

TEST_F(TaskRepositoryTest, ChainLinksEachToThePrevious) {
    std::vector<NewExecuteTask> chain(3, NewExecuteTask{{3, 3}, std::nullopt, 2, {}, {}, "c"});
    auto tasks = repo.create_chain(chain, at());
    ASSERT_TRUE(tasks.ok()) << tasks.status();
    ASSERT_EQ(tasks->size(), 3u);
    EXPECT_FALSE((*tasks)[0].dependency);
    EXPECT_EQ((*tasks)[1].dependency, (*tasks)[0].id);
    EXPECT_EQ((*tasks)[2].dependency, (*tasks)[1].id);
    // A bad element rolls back the whole chain.
    chain[2].priority = 9;
    EXPECT_FALSE(repo.create_chain(chain, at()).ok());
    EXPECT_EQ(repo.list({}, 100, "")->tasks.size(), 3u);
}

TEST_F(TaskRepositoryTest, ListFiltersAndPaginatesExactlyOnceWhileInserting) {
    for (int i = 0; i < 25; ++i) create(2 + i % 3, std::nullopt, i);
    ASSERT_TRUE(repo.create_and_claim_gather("r1", 1, at(30), 60s).ok());
    std::set<domain::TaskId> seen;
    std::string token;
    int pages = 0;
    int inserted = 0;
    do {
        auto page = repo.list({}, 4, token);
        ASSERT_TRUE(page.ok()) << page.status();
        for (const auto& t : page->tasks) EXPECT_TRUE(seen.insert(t.id).second) << t.id;
        token = page->next_page_token;
        ++pages;
        if (inserted < 5) create(2, std::nullopt, 100 + inserted++);  // rows arrive mid-walk
    } while (!token.empty());
    EXPECT_EQ(seen.size(), 26u + 5u);  // later rows sort after the cursor and are seen once
    EXPECT_GE(pages, 8);

    TaskFilter gathers;
    gathers.type = TaskType::kGatherEnvironmentInfo;
    EXPECT_EQ(repo.list(gathers, 0, "")->tasks.size(), 1u);
    TaskFilter running;
    running.status = TaskStatus::kRunning;
    running.robot_id = "r1";
    EXPECT_EQ(repo.list(running, 0, "")->tasks.size(), 1u);
    TaskFilter window;
    window.created_after = at(10);
    window.created_before = at(20);
    EXPECT_EQ(repo.list(window, 0, "")->tasks.size(), 10u);
    EXPECT_TRUE(absl::IsInvalidArgument(repo.list({}, 10, "garbage!").status()));
    EXPECT_TRUE(absl::IsInvalidArgument(repo.list({}, -1, "").status()));
}

TEST_F(TaskRepositoryTest, CancelPendingRunningAndFinished) {
    const auto pending = create();
    auto c = repo.cancel(pending.id, at(1));
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(c->task.status, TaskStatus::kCanceled);
    EXPECT_FALSE(c->notify_robot);
    EXPECT_TRUE(absl::IsFailedPrecondition(repo.cancel(pending.id, at(2)).status()));
    EXPECT_TRUE(absl::IsNotFound(repo.cancel(4242, at(2)).status()));

    const auto t = create();
    const domain::TaskId ids[] = {t.id};
    auto claimed = repo.claim_execute("r7", ids, at(3), 60s);
    ASSERT_TRUE(claimed.ok());
    auto running = repo.cancel(t.id, at(4));
    ASSERT_TRUE(running.ok());
    EXPECT_EQ(running->notify_robot, "r7");
    // The robot's late result is stale.
    EXPECT_TRUE(absl::IsFailedPrecondition(
        repo.record_result(t.id, claimed->front().attempt_token, TaskOutcome::kSucceeded, "", at(5))
            .status()));

    auto gather = repo.create_and_claim_gather("r8", 2, at(6), 60s);
    ASSERT_TRUE(gather.ok());
    ASSERT_TRUE(repo.cancel(gather->id, at(7)).ok());
    EXPECT_FALSE(EnvironmentRepository(pool()).list_doors()[1].is_used);
}

TEST_F(TaskRepositoryTest, SnapshotHoldsPendingTasksPrerequisitesDoorsStations) {
    const auto a = create();
    const auto b = create(2, a.id);
    const domain::TaskId ids[] = {a.id};
    ASSERT_TRUE(repo.claim_execute("r1", ids, at(1), 60s).ok());
    const auto s = repo.load_snapshot();
    ASSERT_EQ(s.pending_execute.size(), 1u);
    EXPECT_EQ(s.pending_execute[0].id, b.id);
    EXPECT_EQ(s.unfinished_ids, std::vector<domain::TaskId>{a.id});
    EXPECT_EQ(s.doors.size(), 2u);
    ASSERT_EQ(s.stations.size(), 1u);
    EXPECT_EQ(s.stations[0].status, domain::StationStatus::kFree);
}

TEST_F(TaskRepositoryTest, ClaimOnlyIfAllStillPending) {
    const auto a = create();
    const auto b = create(2, a.id);
    const domain::TaskId first[] = {a.id};
    ASSERT_TRUE(repo.claim_execute("r1", first, at(1), 60s).ok());
    const domain::TaskId both[] = {a.id, b.id};
    auto lost = repo.claim_execute("r2", both, at(2), 60s);
    EXPECT_TRUE(is_lost_race(lost.status())) << lost.status();
    EXPECT_EQ(repo.get(b.id)->status, TaskStatus::kPending);  // nothing changed
}

// Issue 19: a claim is one statement, one round trip (it was BEGIN, lock, update, COMMIT),
// both when it wins and when it loses the race; the connection counts what it sends.
TEST_F(TaskRepositoryTest, AClaimIsOneRoundTrip) {
    ConnectionPool one({PgEnvironment::get().postgres().connection_url(), 1});
    TaskRepository single(one);
    const auto round_trips = [&] { return one.acquire()->round_trips(); };
    const auto a = create();
    const auto b = create(2, a.id);
    const auto c = create();
    const domain::TaskId warm[] = {c.id};  // prepares the statement on this connection
    ASSERT_TRUE(single.claim_execute("r0", warm, at(1), 60s).ok());
    const auto before = round_trips();
    const domain::TaskId both[] = {a.id, b.id};
    auto won = single.claim_execute("r1", both, at(2), 60s);
    ASSERT_TRUE(won.ok()) << won.status();
    EXPECT_EQ(round_trips() - before, 1u);
    ASSERT_EQ(won->size(), 2u);
    EXPECT_EQ((*won)[0].id, a.id);
    EXPECT_EQ((*won)[1].id, b.id);
    EXPECT_EQ((*won)[0].attempt_token, (*won)[1].attempt_token);
    const auto again = round_trips();
    auto lost = single.claim_execute("r2", both, at(3), 60s);
    EXPECT_TRUE(is_lost_race(lost.status())) << lost.status();
    EXPECT_NE(lost.status().message().find("2 of 2"), std::string_view::npos) << lost.status();
    EXPECT_EQ(round_trips() - again, 1u);
    EXPECT_EQ(repo.get(a.id)->robot_id, "r1");
}

// A chain is one assignment: its tasks share one attempt token, so the robot's one result
// (which carries that token) finishes every task of it. Before the fix each row drew its own
// token and only the first task of a chain ever completed (issue 14).
TEST_F(TaskRepositoryTest, AChainIsOneAttemptAndItsResultFinishesEveryTask) {
    const auto a = create();
    const auto b = create(3, a.id);
    const auto c = create(3, b.id);
    const domain::TaskId chain[] = {a.id, b.id, c.id};
    auto claimed = repo.claim_execute("r1", chain, at(1), 60s);
    ASSERT_TRUE(claimed.ok()) << claimed.status();
    ASSERT_EQ(claimed->size(), 3u);
    const auto token = claimed->front().attempt_token;
    for (const auto& t : *claimed) EXPECT_EQ(t.attempt_token, token) << "task " << t.id;
    for (auto id : chain) {
        auto r = repo.record_result(id, token, TaskOutcome::kSucceeded, "", at(2));
        ASSERT_TRUE(r.ok()) << "task " << id << ": " << r.status();
        EXPECT_EQ(r->status, TaskStatus::kRanToCompletion);
    }
    // Two chains claimed one after the other get different tokens.
    const auto d = create();
    const domain::TaskId next[] = {d.id};
    auto again = repo.claim_execute("r1", next, at(3), 60s);
    ASSERT_TRUE(again.ok());
    EXPECT_NE(again->front().attempt_token, token);
}

// Canceling a task of a chain cancels the rest of the chain, which could never run in order
// without it (before, the later tasks stayed Pending for ever behind a Canceled prerequisite).
TEST_F(TaskRepositoryTest, CancelingAChainTaskCancelsItsDependentsAndNamesTheRunningOnes) {
    const auto a = create();
    const auto b = create(3, a.id);
    const auto c = create(3, b.id);
    const auto other = create();
    const domain::TaskId chain[] = {a.id, b.id, c.id};
    ASSERT_TRUE(repo.claim_execute("r1", chain, at(1), 60s).ok());
    auto r = repo.cancel(b.id, at(2));
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->task.status, TaskStatus::kCanceled);
    EXPECT_EQ(r->notify_robot, "r1");
    EXPECT_EQ(r->notify_task_ids, (std::vector<domain::TaskId>{b.id, c.id}));
    ASSERT_EQ(r->dependents.size(), 1u);
    EXPECT_EQ(r->dependents[0].id, c.id);
    EXPECT_EQ(repo.get(c.id)->status, TaskStatus::kCanceled);
    EXPECT_NE(repo.get(c.id)->last_error.find(std::to_string(b.id)), std::string::npos);
    EXPECT_EQ(repo.get(a.id)->status, TaskStatus::kRunning);  // its prerequisite is untouched
    EXPECT_EQ(repo.get(other.id)->status, TaskStatus::kPending);
    // A pending chain: the same, nobody to tell.
    const auto p = create();
    const auto q = create(3, p.id);
    auto pending = repo.cancel(p.id, at(3));
    ASSERT_TRUE(pending.ok());
    EXPECT_FALSE(pending->notify_robot);
    EXPECT_EQ(repo.get(q.id)->status, TaskStatus::kCanceled);
}

TEST_F(TaskRepositoryTest, EightThreadsNeverDoubleAssign) {
    constexpr int kTasks = 40;
    std::vector<domain::TaskId> ids;
    for (int i = 0; i < kTasks; ++i) ids.push_back(create().id);
    std::mutex mu;
    std::map<domain::TaskId, int> assignments;
    std::atomic<int> lost{0};
    std::vector<std::thread> threads;
    for (int w = 0; w < 8; ++w) {
        threads.emplace_back([&, w] {
            TaskRepository r(pool());
            std::mt19937 rng(static_cast<unsigned>(w));
            for (int attempt = 0; attempt < 200; ++attempt) {
                auto snap = r.load_snapshot();
                if (snap.pending_execute.empty()) return;
                // Everyone goes for the same few tasks to provoke races.
                const auto n = std::min<std::size_t>(2, snap.pending_execute.size());
                std::vector<domain::TaskId> chain;
                for (std::size_t i = 0; i < n; ++i) chain.push_back(snap.pending_execute[i].id);
                if (rng() % 2 && n == 2) std::swap(chain[0], chain[1]);
                auto claimed = r.claim_execute("robot-" + std::to_string(w), chain, at(1), 60s);
                if (!claimed.ok()) {
                    EXPECT_TRUE(is_lost_race(claimed.status())) << claimed.status();
                    ++lost;
                    continue;
                }
                std::lock_guard lock(mu);
                for (const auto& t : *claimed) ++assignments[t.id];
            }
        });
    }
    for (auto& t : threads) t.join();
    EXPECT_EQ(assignments.size(), static_cast<std::size_t>(kTasks));
    for (const auto& [id, count] : assignments) EXPECT_EQ(count, 1) << "task " << id;
    TaskFilter running;
    running.status = TaskStatus::kRunning;
    EXPECT_EQ(repo.list(running, 100, "")->tasks.size(), static_cast<std::size_t>(kTasks));
    std::cout << "lost races: " << lost.load() << "\n";
}

TEST_F(TaskRepositoryTest, GatherAndChargingClaimTheirTarget) {
    auto g = repo.create_and_claim_gather("r1", 1, at(), 60s);
    ASSERT_TRUE(g.ok()) << g.status();
    EXPECT_EQ(g->type, TaskType::kGatherEnvironmentInfo);
    EXPECT_EQ(g->priority, 1);
    EXPECT_EQ(g->status, TaskStatus::kRunning);
    EXPECT_EQ(g->target_id, 1);
    EXPECT_TRUE(is_lost_race(repo.create_and_claim_gather("r2", 1, at(), 60s).status()));
    EXPECT_TRUE(absl::IsNotFound(repo.create_and_claim_gather("r2", 77, at(), 60s).status()));

    auto c = repo.create_and_claim_charging("r1", 1, at(), 60s);
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(c->priority, 5);
    EXPECT_DOUBLE_EQ(c->target.x_m, 7.5);
    EXPECT_TRUE(is_lost_race(repo.create_and_claim_charging("r2", 1, at(), 60s).status()));
    EXPECT_TRUE(absl::IsNotFound(repo.create_and_claim_charging("r2", 9, at(), 60s).status()));
    const auto st = EnvironmentRepository(pool()).list_stations()[0];
    EXPECT_EQ(st.status, domain::StationStatus::kReserved);
    EXPECT_EQ(st.robot_id, "r1");
}

TEST_F(TaskRepositoryTest, OdometryIsSummedOverAttemptsAndAStaleResultAddsNothing) {
    const auto t = create();
    EXPECT_FALSE(repo.get(t.id)->odometry) << "no attempt reported yet";
    const domain::TaskId ids[] = {t.id};
    auto first = repo.claim_execute("r1", ids, at(1), 60s);
    ASSERT_TRUE(first.ok());
    const auto token = first->front().attempt_token;
    auto failed = repo.record_result(t.id, token, TaskOutcome::kFailed, "door closed", at(2),
                                     domain::TaskOdometry{12.5, 0.7, 30});
    ASSERT_TRUE(failed.ok()) << failed.status();
    ASSERT_TRUE(failed->odometry);
    EXPECT_DOUBLE_EQ(failed->odometry->distance_m, 12.5);
    EXPECT_TRUE(absl::IsFailedPrecondition(
        repo.record_result(t.id, token, TaskOutcome::kFailed, "door closed", at(2),
                           domain::TaskOdometry{100, 100, 100})
            .status()));
    auto second = repo.claim_execute("r2", ids, at(3), 60s);
    ASSERT_TRUE(second.ok());
    auto done = repo.record_result(t.id, second->front().attempt_token, TaskOutcome::kSucceeded,
                                   "", at(4), domain::TaskOdometry{7.5, 0.3, 20});
    ASSERT_TRUE(done.ok()) << done.status();
    ASSERT_TRUE(done->odometry);
    EXPECT_DOUBLE_EQ(done->odometry->distance_m, 20.0);
    EXPECT_DOUBLE_EQ(done->odometry->energy_pct, 1.0);
    EXPECT_DOUBLE_EQ(done->odometry->drive_s, 50.0);
    EXPECT_DOUBLE_EQ(repo.get(t.id)->odometry->distance_m, 20.0);
}

TEST_F(TaskRepositoryTest, ResultHandling) {
    const auto t = create();
    const domain::TaskId ids[] = {t.id};
    auto claimed = repo.claim_execute("r1", ids, at(1), 60s);
    ASSERT_TRUE(claimed.ok());
    const auto token = claimed->front().attempt_token;
    EXPECT_TRUE(absl::IsFailedPrecondition(
        repo.record_result(t.id, token + 1000, TaskOutcome::kSucceeded, "", at(2)).status()));
    // Failed execute: back to the queue.
    auto failed = repo.record_result(t.id, token, TaskOutcome::kFailed, "blocked", at(2));
    ASSERT_TRUE(failed.ok()) << failed.status();
    EXPECT_EQ(failed->status, TaskStatus::kPending);
    EXPECT_EQ(failed->attempts, 1);
    EXPECT_EQ(failed->last_error, "blocked");
    EXPECT_FALSE(failed->robot_id);
    // Duplicate of the same result: stale.
    EXPECT_TRUE(absl::IsFailedPrecondition(
        repo.record_result(t.id, token, TaskOutcome::kFailed, "blocked", at(2)).status()));
    auto again = repo.claim_execute("r2", ids, at(3), 60s);
    ASSERT_TRUE(again.ok());
    EXPECT_NE(again->front().attempt_token, token);
    auto done =
        repo.record_result(t.id, again->front().attempt_token, TaskOutcome::kSucceeded, "", at(4));
    ASSERT_TRUE(done.ok());
    EXPECT_EQ(done->status, TaskStatus::kRanToCompletion);
    EXPECT_EQ(done->finish_time, at(4));
    EXPECT_EQ(done->last_error, "blocked");  // kept

    auto g = repo.create_and_claim_gather("r1", 1, at(5), 60s);
    auto gf = repo.record_result(g->id, g->attempt_token, TaskOutcome::kFailed, "lost", at(6));
    ASSERT_TRUE(gf.ok());
    EXPECT_EQ(gf->status, TaskStatus::kError);
    EXPECT_FALSE(EnvironmentRepository(pool()).list_doors()[0].is_used);

    auto c = repo.create_and_claim_charging("r1", 1, at(7), 60s);
    auto cc = repo.record_result(c->id, c->attempt_token, TaskOutcome::kCanceled, "user", at(8));
    ASSERT_TRUE(cc.ok());
    EXPECT_EQ(cc->status, TaskStatus::kCanceled);
    EXPECT_EQ(EnvironmentRepository(pool()).list_stations()[0].status,
              domain::StationStatus::kFree);
}

TEST_F(TaskRepositoryTest, ExpiredLeasesAreRequeued) {
    const auto t = create();
    const domain::TaskId ids[] = {t.id};
    ASSERT_TRUE(repo.claim_execute("r1", ids, at(0), 10s).ok());
    auto g = repo.create_and_claim_gather("r1", 1, at(0), 10s);
    ASSERT_TRUE(g.ok());
    EXPECT_EQ(*repo.renew_lease("r1", at(20)), 2);
    EXPECT_EQ(*repo.requeue_expired_leases(at(15)), 0);
    EXPECT_EQ(*repo.requeue_expired_leases(at(25)), 2);
    EXPECT_EQ(repo.get(t.id)->status, TaskStatus::kPending);
    EXPECT_EQ(repo.get(t.id)->attempts, 1);
    EXPECT_EQ(repo.get(g->id)->status, TaskStatus::kError);
    EXPECT_FALSE(EnvironmentRepository(pool()).list_doors()[0].is_used);
}

TEST_F(TaskRepositoryTest, EveryWriteThatCanChangeTheSnapshotIsCounted) {
    // SnapshotCache relies on this: a snapshot loaded before a counted write is not reused.
    auto n = repo.changes();
    const auto counted = [&](const char* what) {
        EXPECT_EQ(repo.changes(), n + 1) << what;
        n = repo.changes();
    };
    const auto t = create();
    counted("create");
    NewExecuteTask a{{1.0, 2.0}, 1, 3, std::nullopt, std::nullopt, "a"};
    ASSERT_TRUE(repo.create_chain(std::vector<NewExecuteTask>{a, a}, at()).ok());
    counted("chain");
    const domain::TaskId ids[] = {t.id};
    auto claimed = repo.claim_execute("r1", ids, at(1), 10s);
    ASSERT_TRUE(claimed.ok());
    counted("claim");
    EXPECT_TRUE(is_lost_race(repo.claim_execute("r2", ids, at(1), 10s).status()));
    counted("lost claim");  // changed nothing, but counting it costs only a reload
    ASSERT_TRUE(repo.renew_lease("r1", at(30)).ok());
    EXPECT_EQ(repo.changes(), n) << "renew_lease does not change the snapshot";
    ASSERT_TRUE(repo.requeue_expired_leases(at(5)).ok());
    EXPECT_EQ(repo.changes(), n) << "a housekeeping pass that requeued nothing";
    ASSERT_TRUE(repo.record_result(t.id, claimed->front().attempt_token, TaskOutcome::kFailed,
                                   "door closed", at(2))
                    .ok());
    counted("result");
    ASSERT_TRUE(repo.cancel(t.id, at(3)).ok());
    counted("cancel");
    auto g = repo.create_and_claim_gather("r1", 1, at(4), 10s);
    ASSERT_TRUE(g.ok());
    counted("gather");
    ASSERT_TRUE(repo.create_and_claim_charging("r1", 1, at(4), 10s).ok());
    counted("charging");
    EXPECT_EQ(*repo.requeue_expired_leases(at(60)), 2);
    counted("expired leases");
    (void)repo.load_snapshot();
    (void)repo.list({}, 10, "");
    EXPECT_EQ(repo.changes(), n) << "reads";
}

TEST_F(TaskRepositoryTest, DeadlineMissesAreCountedAsDomainMissedDeadlineSaysAndOnlyGrow) {
    // Deadline at t = 100 s for each; the cases of domain::missed_deadline.
    const auto with_deadline = [&](double created) {
        NewExecuteTask n{{1.0, 2.0}, 1, 3, std::nullopt, std::nullopt, "timed"};
        n.deadline = at(100);
        auto t = repo.create_execute_task(n, at(created));
        EXPECT_TRUE(t.ok()) << t.status();
        return *t;
    };
    const auto on_time = with_deadline(0), late = with_deadline(1), pending = with_deadline(2);
    const auto canceled_late = with_deadline(3);
    (void)create();  // no deadline: never a miss
    const auto finish = [&](const domain::Task& t, double when) {
        const auto claimed = repo.claim_execute("r1", std::vector{t.id}, at(when - 1), 60s);
        ASSERT_TRUE(claimed.ok()) << claimed.status();
        ASSERT_TRUE(repo.record_result(t.id, claimed->front().attempt_token,
                                       TaskOutcome::kSucceeded, "", at(when))
                        .ok());
    };
    finish(on_time, 50);
    EXPECT_EQ(repo.count_deadline_misses(at(99)), 0);
    finish(late, 150);
    ASSERT_TRUE(repo.cancel(canceled_late.id, at(160)).ok());
    // At 200: late (finished at 150), pending (unfinished past 100), canceled at 160.
    EXPECT_EQ(repo.count_deadline_misses(at(200)), 3);
    std::int64_t by_domain = 0;
    for (auto id : {on_time.id, late.id, pending.id, canceled_late.id}) {
        by_domain += domain::missed_deadline(*repo.get(id), at(200)) ? 1 : 0;
    }
    EXPECT_EQ(by_domain, 3);
    // Completing the pending one now keeps it a miss.
    finish(pending, 210);
    EXPECT_EQ(repo.count_deadline_misses(at(220)), 3);
}

TEST_F(TaskRepositoryTest, OnlyExecuteTasksCarryADeadline) {
    constexpr Statement kDeadlineOnGather{
        "deadline_on_gather", "UPDATE tasks SET deadline = now() WHERE id = $1"};
    const auto gather = repo.create_and_claim_gather("r1", 1, at(), 60s);
    ASSERT_TRUE(gather.ok()) << gather.status();
    auto conn = pool().acquire();
    try {
        conn->exec(kDeadlineOnGather, gather->id);
        ADD_FAILURE() << "a gather task took a deadline";
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.sqlstate(), "23514");
        EXPECT_NE(std::string(e.what()).find("tasks_deadline_execute_only"), std::string::npos);
    }
}

}  // namespace
}  // namespace roomwise::db::testing
