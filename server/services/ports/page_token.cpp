#include "services/ports/page_token.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <string>

#include "absl/strings/escaping.h"

namespace roomwise::services {
namespace {

constexpr std::string_view kTaskPrefix = "t1:";
constexpr std::string_view kMeasurementPrefix = "m1:";

/// Parses all of `text` as a decimal int64.
std::optional<std::int64_t> parse_int64(std::string_view text) {
    std::int64_t v = 0;
    const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || p != text.data() + text.size()) return std::nullopt;
    return v;
}

/// The token's payload after `prefix`, or nullopt.
std::optional<std::string> payload(std::string_view token, std::string_view prefix) {
    std::string raw;
    if (!absl::WebSafeBase64Unescape(absl::string_view(token.data(), token.size()), &raw) ||
        !raw.starts_with(prefix)) {
        return std::nullopt;
    }
    // Only the exact text the server wrote: the decoder also takes padding and stray '='
    // ("<token>=" or "===="), which must not name a page.
    if (absl::WebSafeBase64Escape(raw) != token) return std::nullopt;
    return raw.substr(prefix.size());
}

}  // namespace

absl::StatusOr<int> page_size_of(int page_size, int default_size, int max_size) {
    if (page_size < 0) {
        return absl::InvalidArgumentError("page_size must be >= 0, got " +
                                          std::to_string(page_size));
    }
    return page_size == 0 ? default_size : std::min(page_size, max_size);
}

std::string encode_task_page_token(const TaskPageKey& last) {
    const auto us =
        std::chrono::duration_cast<std::chrono::microseconds>(last.created_at.time_since_epoch());
    return absl::WebSafeBase64Escape(std::string(kTaskPrefix) + std::to_string(us.count()) + ":" +
                                     std::to_string(last.id));
}

std::optional<TaskPageKey> decode_task_page_token(std::string_view token) {
    const auto rest = payload(token, kTaskPrefix);
    if (!rest) return std::nullopt;
    const auto colon = rest->find(':');
    if (colon == std::string::npos) return std::nullopt;
    const auto us = parse_int64(std::string_view(*rest).substr(0, colon));
    const auto id = parse_int64(std::string_view(*rest).substr(colon + 1));
    if (!us || !id) return std::nullopt;
    // Beyond the nanosecond clock's range the conversion overflows (signed overflow is UB;
    // found with tests/fuzz/list_query_fuzzer): no token the server made says that.
    constexpr auto kMaxMicros =
        std::chrono::duration_cast<std::chrono::microseconds>(domain::Duration::max()).count();
    if (*us > kMaxMicros || *us < -kMaxMicros) return std::nullopt;
    TaskPageKey key;
    key.created_at = domain::Timestamp(
        std::chrono::duration_cast<domain::Duration>(std::chrono::microseconds{*us}));
    key.id = *id;
    return key;
}

std::string encode_measurement_page_token(std::int64_t last_id) {
    return absl::WebSafeBase64Escape(std::string(kMeasurementPrefix) + std::to_string(last_id));
}

std::optional<std::int64_t> decode_measurement_page_token(std::string_view token) {
    const auto rest = payload(token, kMeasurementPrefix);
    if (!rest) return std::nullopt;
    return parse_int64(*rest);
}

}  // namespace roomwise::services
