// Cross-server freshness (issue 19): two servers' sessions on one database; a write committed
// by the other server reaches this server's shared snapshot at once (LISTEN/NOTIFY through
// migration 0009's triggers), however long --snapshot-max-age-ms lets a snapshot live.
#include "db/change_listener.hpp"

#include <thread>

#include "db/building_repository.hpp"
#include "db/task_repository.hpp"
#include "domain/clock.hpp"
#include "pg_fixture.hpp"
#include "services/snapshot_cache.hpp"

namespace roomwise::db::testing {
namespace {

using namespace std::chrono_literals;

/// Waits up to 5 s for `done`.
template <class F>
bool eventually(F done) {
    for (int i = 0; i < 500; ++i) {
        if (done()) return true;
        std::this_thread::sleep_for(10ms);
    }
    return done();
}

TEST(ApplicationNameTest, UrlAndKeywordForms) {
    EXPECT_EQ(with_application_name("postgresql:///roomwise?host=/tmp&port=5", "a"),
              "postgresql:///roomwise?host=/tmp&port=5&application_name=a");
    EXPECT_EQ(with_application_name("postgres://u@h/db", "a"),
              "postgres://u@h/db?application_name=a");
    EXPECT_EQ(with_application_name("host=/tmp dbname=x", "a"), "host=/tmp dbname=x application_name=a");
    EXPECT_NE(unique_session_name("s"), unique_session_name("s"));
}

class TwoServersTest : public PgTest {
protected:
    void SetUp() override {
        PgTest::SetUp();
        ASSERT_TRUE(BuildingRepository(pool()).load_building(small_building()).ok());
    }
    static std::string url(const std::string& name) {
        return with_application_name(PgEnvironment::get().postgres().connection_url(), name);
    }
    NewExecuteTask task() { return {{1.0, 2.0}, 1, 3, std::nullopt, std::nullopt, "deliver"}; }

    const std::string name_a = unique_session_name("server-a");
    const std::string name_b = unique_session_name("server-b");
    ConnectionPool pool_a{{url(name_a), 2}};
    ConnectionPool pool_b{{url(name_b), 2}};
    TaskRepository a{pool_a};
    TaskRepository b{pool_b};
};

TEST_F(TwoServersTest, TheOtherServersWritesReachTheSnapshotAtOnce) {
    ChangeListener listener({url(name_a), name_a}, [this] { a.note_external_change(); });
    ASSERT_TRUE(eventually([&] { return listener.listening(); }));
    // A snapshot may live a minute here: only the notification can make server A reload it.
    services::SnapshotCache cache({[this] { return a.load_snapshot(); },
                                   [this] { return a.changes(); },
                                   [] { return domain::steady_now(); }},
                                  60s);
    EXPECT_TRUE(cache.get().snapshot->pending_execute.empty());

    // Server B submits a task: A's next snapshot holds it.
    const auto before = a.changes();
    auto submitted = b.create_execute_task(task(), at());
    ASSERT_TRUE(submitted.ok()) << submitted.status();
    ASSERT_TRUE(eventually([&] { return a.changes() > before; }));
    ASSERT_EQ(cache.get().snapshot->pending_execute.size(), 1u);

    // Server B claims it: A's next snapshot no longer offers it.
    const auto before_claim = a.changes();
    const domain::TaskId ids[] = {submitted->id};
    ASSERT_TRUE(b.claim_execute("robot-of-b", ids, at(1), 60s).ok());
    ASSERT_TRUE(eventually([&] { return a.changes() > before_claim; }));
    EXPECT_TRUE(cache.get().snapshot->pending_execute.empty());
    EXPECT_EQ(cache.loads(), 3u);
}

TEST_F(TwoServersTest, OwnWritesAndLeaseRenewalsAreNotNotifiedAsForeign) {
    std::atomic<int> foreign{0};
    ChangeListener listener({url(name_a), name_a}, [&] { ++foreign; });
    ASSERT_TRUE(eventually([&] { return listener.listening(); }));
    auto own = a.create_execute_task(task(), at());
    ASSERT_TRUE(own.ok());
    const domain::TaskId ids[] = {own->id};
    ASSERT_TRUE(a.claim_execute("robot-of-a", ids, at(1), 60s).ok());
    ASSERT_TRUE(b.renew_lease("robot-of-a", at(100)).ok());  // B, but nothing a decision reads
    // A marker write by B: once its notification is in, everything before it has arrived too.
    ASSERT_TRUE(b.create_and_claim_gather("robot-of-b", 1, at(2), 60s).ok());
    ASSERT_TRUE(eventually([&] { return foreign.load() >= 1; }));
    std::this_thread::sleep_for(300ms);
    EXPECT_EQ(foreign.load(), 1);
    EXPECT_EQ(listener.received(), 1u);
}

}  // namespace
}  // namespace roomwise::db::testing
