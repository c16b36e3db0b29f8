#pragma once

#include <string_view>

namespace roomwise::db {

/// A named SQL statement with `$1..$n` placeholders. Every query is one of these, defined as an
/// `inline constexpr` constant next to the code that runs it (userver's `Query kSelectValue{...}`);
/// values travel as parameters, never spliced into the text.
struct Statement {
    std::string_view name;  ///< shows in logs and error messages
    std::string_view sql;
};

/// First statement of a transaction whose loss in a crash is harmless (lease renewals, robot
/// presence): its COMMIT returns without waiting for the WAL flush. Durable writes (tasks,
/// measurements, results) never use it.
inline constexpr Statement kAsyncCommit{
    "async_commit", "SELECT set_config('synchronous_commit', 'off', true)"};

}  // namespace roomwise::db
