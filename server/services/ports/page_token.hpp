#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "domain/time.hpp"

/// AIP-158 page tokens of the stores' keyset pagination (TaskStore::list,
/// MeasurementStore::list_measurements), one format for every implementation. Opaque to
/// clients: web-safe base64 of a versioned key ("t1:<created_at µs>:<id>" for tasks, "m1:<id>"
/// for measurements). Decoding is pure so it can be unit-tested and fuzzed without a store.
namespace roomwise::services {

/// Where a task page ends: the (created_at, id) of its last row.
struct TaskPageKey {
    domain::Timestamp created_at;
    std::int64_t id = 0;
};

/// The rows a listing returns for a requested `page_size`: `default_size` for 0, at most
/// `max_size`; INVALID_ARGUMENT naming the value when negative.
[[nodiscard]] absl::StatusOr<int> page_size_of(int page_size, int default_size, int max_size);

[[nodiscard]] std::string encode_task_page_token(const TaskPageKey& last);
/// nullopt for anything `encode_task_page_token` did not make (or could not have made).
[[nodiscard]] std::optional<TaskPageKey> decode_task_page_token(std::string_view token);

[[nodiscard]] std::string encode_measurement_page_token(std::int64_t last_id);
[[nodiscard]] std::optional<std::int64_t> decode_measurement_page_token(std::string_view token);

}  // namespace roomwise::services
