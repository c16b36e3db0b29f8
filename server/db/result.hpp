#pragma once

#include <libpq-fe.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "domain/time.hpp"

namespace roomwise::db {

struct PgResultDeleter {
    void operator()(PGresult* r) const { PQclear(r); }
};
/// Owning handle of a libpq result.
using PgResultPtr = std::unique_ptr<PGresult, PgResultDeleter>;

class Result;

/// One row of a Result. `get<T>(column)` reads the text value as T; a NULL read as a
/// non-optional T, or text that does not parse as T, is a bug (DatabaseError "22000").
class Row {
public:
    Row(const Result& result, int row) : result_(&result), row_(row) {}

    [[nodiscard]] bool is_null(int column) const;
    [[nodiscard]] std::string_view text(int column) const;

    /// Supported T: bool, int, std::int64_t, double, std::string, domain::Timestamp,
    /// std::chrono::seconds (a `time` column), std::vector<std::string> (a one-dimensional
    /// `text[]` without NULLs), and std::optional of any of them.
    template <class T>
    [[nodiscard]] T get(int column) const;

private:
    const Result* result_;
    int row_;
};

/// The rows a statement returned.
class Result {
public:
    explicit Result(PgResultPtr r) : r_(std::move(r)) {}

    [[nodiscard]] int size() const { return PQntuples(r_.get()); }
    [[nodiscard]] bool empty() const { return size() == 0; }
    [[nodiscard]] Row operator[](int row) const { return Row(*this, row); }
    /// Rows changed by INSERT/UPDATE/DELETE.
    [[nodiscard]] long affected() const;
    [[nodiscard]] PGresult* raw() const { return r_.get(); }

    class Iterator {
    public:
        Iterator(const Result* r, int i) : r_(r), i_(i) {}
        Row operator*() const { return Row(*r_, i_); }
        Iterator& operator++() {
            ++i_;
            return *this;
        }
        bool operator!=(const Iterator& o) const { return i_ != o.i_; }

    private:
        const Result* r_;
        int i_;
    };
    [[nodiscard]] Iterator begin() const { return {this, 0}; }
    [[nodiscard]] Iterator end() const { return {this, size()}; }

private:
    PgResultPtr r_;
};

namespace detail {
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
[[noreturn]] void throw_bad_value(std::string_view what, std::string_view text, int column);
bool parse_bool(std::string_view s);
std::int64_t parse_int64(std::string_view s, int column);
double parse_double(std::string_view s, int column);
domain::Timestamp parse_timestamp_or_throw(std::string_view s, int column);
std::chrono::seconds parse_time_or_throw(std::string_view s, int column);
std::vector<std::string> parse_text_array_or_throw(std::string_view s, int column);
}  // namespace detail

template <class T>
T Row::get(int column) const {
    if constexpr (detail::IsOptional<T>::value) {
        if (is_null(column)) return std::nullopt;
        return get<typename T::value_type>(column);
    } else {
        if (is_null(column)) detail::throw_bad_value("NULL for a non-optional value", "", column);
        const std::string_view s = text(column);
        if constexpr (std::is_same_v<T, bool>) {
            return detail::parse_bool(s);
        } else if constexpr (std::is_same_v<T, int>) {
            return static_cast<int>(detail::parse_int64(s, column));
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
            return detail::parse_int64(s, column);
        } else if constexpr (std::is_same_v<T, double>) {
            return detail::parse_double(s, column);
        } else if constexpr (std::is_same_v<T, std::string>) {
            return std::string(s);
        } else if constexpr (std::is_same_v<T, domain::Timestamp>) {
            return detail::parse_timestamp_or_throw(s, column);
        } else if constexpr (std::is_same_v<T, std::chrono::seconds>) {
            return detail::parse_time_or_throw(s, column);
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            return detail::parse_text_array_or_throw(s, column);
        } else {
            static_assert(sizeof(T) == 0, "unsupported column type");
        }
    }
}

}  // namespace roomwise::db
