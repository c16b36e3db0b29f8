#include "db/result.hpp"

#include <charconv>
#include <cstdlib>
#include <string>

#include "db/errors.hpp"
#include "db/pg_text.hpp"

namespace roomwise::db {

bool Row::is_null(int column) const { return PQgetisnull(result_->raw(), row_, column) != 0; }

std::string_view Row::text(int column) const {
    return {PQgetvalue(result_->raw(), row_, column),
            static_cast<std::size_t>(PQgetlength(result_->raw(), row_, column))};
}

long Result::affected() const {
    const char* n = PQcmdTuples(r_.get());
    return (n && *n) ? std::strtol(n, nullptr, 10) : 0;
}

namespace detail {

void throw_bad_value(std::string_view what, std::string_view text, int column) {
    throw DatabaseError("22000", "column " + std::to_string(column) + ": " + std::string(what) +
                                     (text.empty() ? "" : " '" + std::string(text) + "'"));
}

bool parse_bool(std::string_view s) { return s == "t"; }

std::int64_t parse_int64(std::string_view s, int column) {
    std::int64_t v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || p != s.data() + s.size()) throw_bad_value("not an integer", s, column);
    return v;
}

double parse_double(std::string_view s, int column) {
    const std::string copy(s);  // strtod needs a terminator; also handles "Infinity"/"NaN"
    char* end = nullptr;
    const double v = std::strtod(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size()) throw_bad_value("not a number", s, column);
    return v;
}

domain::Timestamp parse_timestamp_or_throw(std::string_view s, int column) {
    auto t = parse_timestamp(s);
    if (!t) throw_bad_value("not a UTC timestamp", s, column);
    return *t;
}

std::chrono::seconds parse_time_or_throw(std::string_view s, int column) {
    auto t = parse_time_of_day(s);
    if (!t) throw_bad_value("not a time of day", s, column);
    return *t;
}

std::vector<std::string> parse_text_array_or_throw(std::string_view s, int column) {
    auto a = parse_text_array(s);
    if (!a) throw_bad_value("not a text[] without NULLs", s, column);
    return std::move(*a);
}

}  // namespace detail
}  // namespace roomwise::db
