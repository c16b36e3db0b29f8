#include "db/connection.hpp"

#include <string>

#include "db/errors.hpp"

namespace roomwise::db {
namespace {

inline constexpr Statement kSetSession{
    "set_session",
    "SELECT set_config('TimeZone', 'UTC', false), set_config('DateStyle', 'ISO', false)"};

// Server NOTICEs ("relation already exists, skipping") are not errors; libpq would print them
// to stderr.
void ignore_notice(void*, const char*) {}

bool is_connection_sqlstate(std::string_view s) {
    // 08: connection exception; 57P01..57P03: admin/crash shutdown, cannot connect now.
    return s.starts_with("08") || s == "57P01" || s == "57P02" || s == "57P03";
}

bool is_transaction_control(std::string_view sql) {
    return sql.starts_with("BEGIN") || sql.starts_with("COMMIT") || sql.starts_with("ROLLBACK");
}

constexpr std::string_view kUnknownPreparedStatement = "26000";  // invalid_sql_statement_name
constexpr std::string_view kDuplicatePreparedStatement = "42P05";  // duplicate_prepared_statement

std::string_view sqlstate(const PGresult* r) {
    const char* s = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
    return s ? std::string_view(s) : std::string_view();
}

}  // namespace

std::unique_ptr<Connection> Connection::connect(const std::string& url) {
    PgConnPtr c(PQconnectdb(url.c_str()));
    if (!c || PQstatus(c.get()) != CONNECTION_OK) {
        std::string msg = c ? PQerrorMessage(c.get()) : "out of memory";
        while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
        throw DatabaseUnavailable("cannot connect to PostgreSQL at '" + url + "': " + msg);
    }
    PQsetNoticeProcessor(c.get(), ignore_notice, nullptr);
    std::unique_ptr<Connection> conn(new Connection(std::move(c)));
    conn->set_session();
    return conn;
}

void Connection::set_session() { exec(kSetSession); }

const std::string* Connection::prepared_name(const Statement& stmt, int n_params) {
    if (!prepare_ || is_transaction_control(stmt.sql)) return nullptr;
    std::string sql(stmt.sql);
    if (auto it = prepared_.find(sql); it != prepared_.end()) return &it->second;
    std::string name = "rw_" + std::to_string(++prepared_count_);  // never reused in a session
    ++round_trips_;
    PGresult* r = PQprepare(conn_.get(), name.c_str(), sql.c_str(), n_params, nullptr);
    if (r && PQresultStatus(r) == PGRES_FATAL_ERROR && sqlstate(r) == kDuplicatePreparedStatement) {
        // Another client's statement of that name on this backend: a pooler shares backends
        // between connections. Names cannot be trusted here; run everything unprepared.
        PQclear(r);
        stop_preparing();
        return nullptr;
    }
    if (!r || PQresultStatus(r) != PGRES_COMMAND_OK) throw_error(stmt.name, r);
    PQclear(r);
    return &prepared_.emplace(std::move(sql), std::move(name)).first->second;
}

void Connection::stop_preparing() {
    prepare_ = false;
    prepared_.clear();
}

Result Connection::exec_params(const Statement& stmt,
                               std::span<const std::optional<std::string>> params) {
    std::vector<const char*> values;
    values.reserve(params.size());
    for (const auto& p : params) values.push_back(p ? p->c_str() : nullptr);
    const int n = static_cast<int>(values.size());
    const std::string* name = prepared_name(stmt, n);
    PGresult* r = nullptr;
    if (name) {
        ++round_trips_;
        r = PQexecPrepared(conn_.get(), name->c_str(), n, values.data(), nullptr, nullptr, 0);
    }
    auto status = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
    if (name && status == PGRES_FATAL_ERROR && r && sqlstate(r) == kUnknownPreparedStatement) {
        // The session forgot it (DISCARD ALL, or a transaction-mode pooler that moved us to
        // another backend): run it unprepared, and from now on everything.
        PQclear(r);
        r = nullptr;
        stop_preparing();
        name = nullptr;
    }
    if (!name) {
        ++round_trips_;
        const std::string sql(stmt.sql);
        r = PQexecParams(conn_.get(), sql.c_str(), n, nullptr, values.data(), nullptr, nullptr, 0);
        status = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
    }
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) throw_error(stmt.name, r);
    return Result(PgResultPtr(r));
}

void Connection::exec_script(std::string_view name, const std::string& sql) {
    ++round_trips_;
    PGresult* r = PQexec(conn_.get(), sql.c_str());
    const auto status = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) throw_error(name, r);
    PQclear(r);
}

void Connection::throw_error(std::string_view name, PGresult* r) {
    PgResultPtr owned(r);
    const char* state = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
    std::string msg = r ? PQresultErrorMessage(r) : "";
    if (msg.empty()) msg = PQerrorMessage(conn_.get());
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    const std::string what = std::string(name) + ": " + msg;
    if (PQstatus(conn_.get()) == CONNECTION_BAD || !state || is_connection_sqlstate(state)) {
        throw DatabaseUnavailable(what);
    }
    throw DatabaseError(state, what);
}

bool Connection::is_ok() const { return PQstatus(conn_.get()) == CONNECTION_OK; }

bool Connection::in_transaction() const {
    const auto s = PQtransactionStatus(conn_.get());
    return s == PQTRANS_INTRANS || s == PQTRANS_INERROR || s == PQTRANS_ACTIVE;
}

void Connection::reset() {
    prepared_.clear();  // a new session knows none of them (and may prepare again)
    prepare_ = true;
    PQreset(conn_.get());
    if (PQstatus(conn_.get()) != CONNECTION_OK) {
        std::string msg = PQerrorMessage(conn_.get());
        while (!msg.empty() && msg.back() == '\n') msg.pop_back();
        throw DatabaseUnavailable("cannot reconnect to PostgreSQL: " + msg);
    }
    set_session();
}

}  // namespace roomwise::db
