#pragma once

// Shared by the gateway fuzzers: turns fuzz bytes into an HTTP request the way cpp-httplib
// would hand it to the gateway (query split on '&' and '=', percent-decoded).

#include <cstdint>
#include <string>
#include <string_view>

#include "gateway/gateway.hpp"

namespace roomwise::fuzz {

inline int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/// Percent-decoding as httplib's decode_url does for query strings ('+' is a space).
inline std::string percent_decode(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && hex_value(s[i + 1]) >= 0 &&
            hex_value(s[i + 2]) >= 0) {
            out += static_cast<char>(hex_value(s[i + 1]) * 16 + hex_value(s[i + 2]));
            i += 2;
        } else if (s[i] == '+') {
            out += ' ';
        } else {
            out += s[i];
        }
    }
    return out;
}

inline void parse_query(std::string_view q, gateway::HttpRequest& req) {
    while (!q.empty()) {
        const auto amp = q.find('&');
        const auto pair = q.substr(0, amp);
        const auto eq = pair.find('=');
        if (!pair.empty()) {
            req.query.emplace(
                percent_decode(pair.substr(0, eq)),
                eq == std::string_view::npos ? "" : percent_decode(pair.substr(eq + 1)));
        }
        if (amp == std::string_view::npos) break;
        q.remove_prefix(amp + 1);
    }
}

/// "METHOD /path?query\nbody" -> a request.
inline gateway::HttpRequest request_from_bytes(std::string_view in) {
    gateway::HttpRequest req;
    const auto nl = in.find('\n');
    const auto line = in.substr(0, nl);
    req.body = nl == std::string_view::npos ? "" : std::string(in.substr(nl + 1));
    const auto space = line.find(' ');
    req.method = std::string(line.substr(0, space));
    auto target = space == std::string_view::npos ? std::string_view{} : line.substr(space + 1);
    const auto qm = target.find('?');
    req.path = std::string(target.substr(0, qm));
    if (qm != std::string_view::npos) parse_query(target.substr(qm + 1), req);
    return req;
}

}  // namespace roomwise::fuzz
