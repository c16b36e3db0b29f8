// Connection against the embedded cluster: statements are prepared once per session and keep
// working when the session forgets them or the connection is reset.
#include "db/connection.hpp"

#include <gtest/gtest.h>

#include <string>

#include "db/errors.hpp"
#include "db/transaction.hpp"
#include "pg_fixture.hpp"

namespace roomwise::db::testing {
namespace {

inline constexpr Statement kAddOne{"add_one", "SELECT $1::int + 1"};
inline constexpr Statement kAddOneAgain{"add_one", "SELECT $1::int + 100"};  // same name, other SQL
inline constexpr Statement kPreparedCount{
    "prepared_count", "SELECT count(*) FROM pg_prepared_statements WHERE statement LIKE 'SELECT $1::int + %'"};
inline constexpr Statement kDeallocateAll{"deallocate_all", "DEALLOCATE ALL"};
inline constexpr Statement kBadSql{"bad_sql", "SELECT no_such_column FROM doors"};

std::unique_ptr<Connection> connect() {
    return Connection::connect(PgEnvironment::get().postgres().connection_url());
}

int value(Result r) { return r[0].get<int>(0); }

TEST(ConnectionTest, StatementsArePreparedOncePerSessionAndKeyedByTheirText) {
    auto c = connect();
    EXPECT_EQ(value(c->exec(kAddOne, 1)), 2);
    EXPECT_EQ(value(c->exec(kAddOne, 41)), 42);
    EXPECT_EQ(value(c->exec(kAddOneAgain, 1)), 101);  // a name is no key: the text is
    EXPECT_EQ(c->exec(kPreparedCount)[0].get<std::int64_t>(0), 2);
}

TEST(ConnectionTest, ASessionThatForgotItsStatementsStillRunsThemUnprepared) {
    auto c = connect();
    EXPECT_EQ(value(c->exec(kAddOne, 1)), 2);
    c->exec(kDeallocateAll);  // what a transaction-mode pooler's next backend looks like
    EXPECT_EQ(value(c->exec(kAddOne, 2)), 3);
    EXPECT_EQ(value(c->exec(kAddOne, 3)), 4);
    EXPECT_EQ(value(c->exec(kAddOneAgain, 3)), 103);
    EXPECT_EQ(c->exec(kPreparedCount)[0].get<std::int64_t>(0), 0) << "it stopped preparing";
    c->reset();  // a new session prepares again
    EXPECT_EQ(value(c->exec(kAddOne, 4)), 5);
    EXPECT_EQ(c->exec(kPreparedCount)[0].get<std::int64_t>(0), 1);
}

TEST(ConnectionTest, ANameTakenBySomeoneElseOnTheBackendMeansRunningUnprepared) {
    // Behind a pooler that shares backends, another client's rw_1 may already be there.
    auto c = connect();
    // The session's own set-up statement is rw_1; the next names are taken, unprepared, as by
    // another client on a shared backend.
    std::string take;
    for (int i = 2; i <= 10; ++i) take += "PREPARE rw_" + std::to_string(i) + " AS SELECT 7;";
    c->exec_script("take_names", take);
    EXPECT_EQ(value(c->exec(kAddOne, 1)), 2);  // its rw_2 is refused (42P05): unprepared
    EXPECT_EQ(value(c->exec(kAddOne, 2)), 3);
    EXPECT_EQ(value(c->exec(kAddOneAgain, 2)), 102);
    EXPECT_EQ(c->exec(kPreparedCount)[0].get<std::int64_t>(0), 0) << "it stopped preparing";
}

TEST(ConnectionTest, AResetSessionPreparesAgain) {
    auto c = connect();
    EXPECT_EQ(value(c->exec(kAddOne, 1)), 2);
    c->reset();
    EXPECT_EQ(value(c->exec(kAddOne, 5)), 6);
}

TEST(ConnectionTest, ErrorsInPreparationAreReportedLikeErrorsInExecution) {
    auto c = connect();
    EXPECT_THROW(c->exec(kBadSql), DatabaseError);
    {
        // A statement first seen inside a failed transaction cannot be prepared there; the
        // rollback still runs and the statement works afterwards.
        Transaction tx(*c);
        EXPECT_THROW(c->exec(kBadSql), DatabaseError);
        EXPECT_THROW(c->exec(kAddOne, 1), DatabaseError);  // "current transaction is aborted"
    }
    EXPECT_FALSE(c->in_transaction());
    EXPECT_EQ(value(c->exec(kAddOne, 1)), 2);
}

}  // namespace
}  // namespace roomwise::db::testing
