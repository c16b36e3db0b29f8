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

Result Connection::exec_params(const Statement& stmt,
                               std::span<const std::optional<std::string>> params) {
    std::vector<const char*> values;
    values.reserve(params.size());
    for (const auto& p : params) values.push_back(p ? p->c_str() : nullptr);
    const std::string sql(stmt.sql);
    PGresult* r = PQexecParams(conn_.get(), sql.c_str(), static_cast<int>(values.size()), nullptr,
                               values.data(), nullptr, nullptr, 0);
    const auto status = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) throw_error(stmt.name, r);
    return Result(PgResultPtr(r));
}

void Connection::exec_script(std::string_view name, const std::string& sql) {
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
    PQreset(conn_.get());
    if (PQstatus(conn_.get()) != CONNECTION_OK) {
        std::string msg = PQerrorMessage(conn_.get());
        while (!msg.empty() && msg.back() == '\n') msg.pop_back();
        throw DatabaseUnavailable("cannot reconnect to PostgreSQL: " + msg);
    }
    set_session();
}

}  // namespace roomwise::db
