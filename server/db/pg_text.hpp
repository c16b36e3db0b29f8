#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "domain/time.hpp"

namespace roomwise::db {

/// Text forms of values as PostgreSQL reads and writes them (the session runs with
/// TimeZone=UTC, DateStyle=ISO; see Connection). Timestamps keep microseconds, like timestamptz.

/// "2020-06-01 09:00:02.123456+00"
[[nodiscard]] std::string format_timestamp(domain::Timestamp t);
/// Parses timestamptz output in UTC ("2020-06-01 09:00:02[.ffffff]+00"); nullopt if malformed.
[[nodiscard]] std::optional<domain::Timestamp> parse_timestamp(std::string_view s);
/// Time of day "HH:MM:SS", 0..86400 s ("24:00:00" is PostgreSQL's end of day).
[[nodiscard]] std::string format_time_of_day(std::chrono::seconds s);
[[nodiscard]] std::optional<std::chrono::seconds> parse_time_of_day(std::string_view s);

/// Array literal for `$n::type[]`: every element double-quoted and escaped; nullopt -> NULL.
[[nodiscard]] std::string format_array(std::span<const std::optional<std::string>> elements);

/// Parses a one-dimensional text[] as PostgreSQL prints it ("{a,\"b c\",\"q\\\"\"}"); nullopt
/// if malformed or holding a NULL element.
[[nodiscard]] std::optional<std::vector<std::string>> parse_text_array(std::string_view s);

/// Text parameter of one value; nullopt is SQL NULL. Overloads cover what the repositories bind.
[[nodiscard]] inline std::optional<std::string> to_param(std::nullopt_t) { return std::nullopt; }
[[nodiscard]] inline std::optional<std::string> to_param(const std::string& v) { return v; }
[[nodiscard]] inline std::optional<std::string> to_param(std::string_view v) {
    return std::string(v);
}
[[nodiscard]] inline std::optional<std::string> to_param(const char* v) { return std::string(v); }
[[nodiscard]] inline std::optional<std::string> to_param(bool v) {
    return std::string(v ? "t" : "f");
}
[[nodiscard]] inline std::optional<std::string> to_param(int v) { return std::to_string(v); }
[[nodiscard]] inline std::optional<std::string> to_param(long v) { return std::to_string(v); }
[[nodiscard]] inline std::optional<std::string> to_param(long long v) { return std::to_string(v); }
[[nodiscard]] std::optional<std::string> to_param(double v);
[[nodiscard]] inline std::optional<std::string> to_param(domain::Timestamp v) {
    return format_timestamp(v);
}
template <class T>
[[nodiscard]] std::optional<std::string> to_param(const std::optional<T>& v) {
    if (!v) return std::nullopt;
    return to_param(*v);
}
template <class T>
[[nodiscard]] std::optional<std::string> to_param(const std::vector<T>& v) {
    std::vector<std::optional<std::string>> parts;
    parts.reserve(v.size());
    for (const auto& e : v) parts.push_back(to_param(e));
    return format_array(parts);
}
/// std::vector<bool> is not a container of bool; spelled out.
[[nodiscard]] std::optional<std::string> to_param(const std::vector<bool>& v);

}  // namespace roomwise::db
