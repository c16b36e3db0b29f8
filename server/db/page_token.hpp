#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "domain/time.hpp"

/// AIP-158 page tokens of the repositories' keyset pagination. Opaque to clients: web-safe
/// base64 of a versioned key ("t1:<created_at µs>:<id>" for tasks, "m1:<id>" for measurements).
/// Decoding is pure so it can be unit-tested and fuzzed without a database.
namespace roomwise::db {

/// Where a task page ends: the (created_at, id) of its last row.
struct TaskPageKey {
    domain::Timestamp created_at;
    std::int64_t id = 0;
};

[[nodiscard]] std::string encode_task_page_token(const TaskPageKey& last);
/// nullopt for anything `encode_task_page_token` did not make (or could not have made).
[[nodiscard]] std::optional<TaskPageKey> decode_task_page_token(std::string_view token);

[[nodiscard]] std::string encode_measurement_page_token(std::int64_t last_id);
[[nodiscard]] std::optional<std::int64_t> decode_measurement_page_token(std::string_view token);

}  // namespace roomwise::db
