#include "db/pg_text.hpp"

#include <charconv>
#include <cstdio>

namespace roomwise::db {
namespace {

bool parse_int(std::string_view s, int& out) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc{} && p == s.data() + s.size();
}

}  // namespace

std::string format_timestamp(domain::Timestamp t) {
    using namespace std::chrono;
    const auto us = floor<microseconds>(t);
    const auto day = floor<days>(us);
    const year_month_day ymd{day};
    const hh_mm_ss hms{us - day};
    char buf[48];
    std::snprintf(buf, sizeof buf, "%04d-%02u-%02u %02d:%02d:%02d.%06lld+00", int(ymd.year()),
                  unsigned(ymd.month()), unsigned(ymd.day()), int(hms.hours().count()),
                  int(hms.minutes().count()), int(hms.seconds().count()),
                  static_cast<long long>(hms.subseconds().count()));
    return buf;
}

std::optional<domain::Timestamp> parse_timestamp(std::string_view s) {
    using namespace std::chrono;
    // YYYY-MM-DD HH:MM:SS[.f{1,6}]+00
    if (s.size() < 22 || s[4] != '-' || s[7] != '-' || s[10] != ' ' || s[13] != ':' ||
        s[16] != ':') {
        return std::nullopt;
    }
    int y = 0, mo = 0, d = 0, h = 0, mi = 0, se = 0;
    if (!parse_int(s.substr(0, 4), y) || !parse_int(s.substr(5, 2), mo) ||
        !parse_int(s.substr(8, 2), d) || !parse_int(s.substr(11, 2), h) ||
        !parse_int(s.substr(14, 2), mi) || !parse_int(s.substr(17, 2), se)) {
        return std::nullopt;
    }
    std::size_t pos = 19;
    long long frac_us = 0;
    if (pos < s.size() && s[pos] == '.') {
        ++pos;
        int digits = 0;
        while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') {
            if (digits < 6) frac_us = frac_us * 10 + (s[pos] - '0');
            ++digits;
            ++pos;
        }
        for (; digits < 6; ++digits) frac_us *= 10;
    }
    if (s.substr(pos) != "+00") return std::nullopt;
    const year_month_day ymd{year{y}, month{unsigned(mo)}, day{unsigned(d)}};
    if (!ymd.ok()) return std::nullopt;
    return time_point_cast<domain::Duration>(sys_days{ymd} + hours{h} + minutes{mi} + seconds{se} +
                                             microseconds{frac_us});
}

std::string format_time_of_day(std::chrono::seconds s) {
    const long long t = s.count();
    char buf[64];
    std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld", t / 3600, (t / 60) % 60, t % 60);
    return buf;
}

std::optional<std::chrono::seconds> parse_time_of_day(std::string_view s) {
    if (s.size() < 8 || s[2] != ':' || s[5] != ':') return std::nullopt;
    int h = 0, m = 0, sec = 0;
    if (!parse_int(s.substr(0, 2), h) || !parse_int(s.substr(3, 2), m) ||
        !parse_int(s.substr(6, 2), sec)) {
        return std::nullopt;
    }
    return std::chrono::seconds{h * 3600 + m * 60 + sec};
}

std::string format_array(std::span<const std::optional<std::string>> elements) {
    std::string out = "{";
    bool first = true;
    for (const auto& e : elements) {
        if (!first) out += ',';
        first = false;
        if (!e) {
            out += "NULL";
            continue;
        }
        out += '"';
        for (char c : *e) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        out += '"';
    }
    out += '}';
    return out;
}

std::optional<std::vector<std::string>> parse_text_array(std::string_view s) {
    if (s.size() < 2 || s.front() != '{' || s.back() != '}') return std::nullopt;
    std::vector<std::string> out;
    const std::size_t end = s.size() - 1;
    std::size_t i = 1;
    if (i == end) return out;
    while (true) {
        std::string e;
        if (s[i] == '"') {
            for (++i; i < end && s[i] != '"'; ++i) {
                if (s[i] == '\\' && ++i == end) return std::nullopt;
                e += s[i];
            }
            if (i == end) return std::nullopt;  // no closing quote
            ++i;
        } else {
            for (; i < end && s[i] != ','; ++i) e += s[i];
            // Unquoted NULL is a NULL element (a string "NULL" is printed quoted).
            if (e.empty() || e == "NULL") return std::nullopt;
        }
        out.push_back(std::move(e));
        if (i == end) return out;
        if (s[i] != ',') return std::nullopt;
        ++i;
    }
}

std::optional<std::string> to_param(double v) {
    char buf[32];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
    return std::string(buf, p);
}

std::optional<std::string> to_param(const std::vector<bool>& v) {
    std::vector<std::optional<std::string>> parts;
    parts.reserve(v.size());
    for (bool b : v) parts.push_back(to_param(b));
    return format_array(parts);
}

}  // namespace roomwise::db
