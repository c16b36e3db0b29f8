#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace roomwise::app {

/// glibc's per-thread cache (tcache) keeps up to 7 freed chunks of each size up to 1 KiB in
/// every thread. The server runs one thread per robot stream (synchronous gRPC), so 220 streams
/// hold up to ~60 MiB that no other thread can reuse, filled slowly as each thread meets more
/// sizes: in the 200-robot soak the server's heap "in use" grew 9.5 MB in four minutes with the
/// cache, 1.1 MB without, at the same CPU (docs/benchmarks.md, soak). glibc reads the setting
/// only at start-up (GLIBC_TUNABLES), so the server sets it and executes itself again.

/// The tunable that turns the cache off.
inline constexpr std::string_view kNoThreadCacheTunable = "glibc.malloc.tcache_count=0";

/// What GLIBC_TUNABLES must become for the server: `current` (nullopt: unset) with
/// kNoThreadCacheTunable added, or nullopt when `current` already sets a tcache count (a user's
/// own choice, e.g. glibc.malloc.tcache_count=7 for glibc's default, or this process after its
/// re-execution).
[[nodiscard]] std::optional<std::string> tunables_without_thread_cache(
    std::optional<std::string_view> current);

/// If GLIBC_TUNABLES needs the setting, sets it and re-executes /proc/self/exe with `argv` (same
/// pid); returns only when nothing was needed or the exec failed (then the server runs with
/// glibc's default and says so on stderr).
void run_without_thread_cache(char** argv);

}  // namespace roomwise::app
