#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace roomwise::gateway {

/// Parses the query part of a URL (after '?', without it): pairs separated by '&', each split
/// at its first '=' (a value is everything after it, '=' included), keys and values
/// percent-decoded with '+' as a space. A pair without '=' has an empty value; empty pairs
/// ('&&') are skipped. Nullopt when a '%' is not followed by two hex digits, so a mangled
/// parameter is refused rather than guessed at.
[[nodiscard]] std::optional<std::multimap<std::string, std::string>> parse_query_string(
    std::string_view query);

/// Percent-decodes `text` ('+' is a space); nullopt on a malformed escape.
[[nodiscard]] std::optional<std::string> percent_decode(std::string_view text);

}  // namespace roomwise::gateway
