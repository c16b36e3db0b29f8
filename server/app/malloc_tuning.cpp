#include "app/malloc_tuning.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace roomwise::app {

std::optional<std::string> tunables_without_thread_cache(std::optional<std::string_view> current) {
    if (!current || current->empty()) return std::string(kNoThreadCacheTunable);
    // GLIBC_TUNABLES is name=value pairs separated by ':'.
    std::string_view rest = *current;
    while (!rest.empty()) {
        const auto end = rest.find(':');
        const auto item = rest.substr(0, end);
        if (item.substr(0, item.find('=')) == "glibc.malloc.tcache_count") return std::nullopt;
        if (end == std::string_view::npos) break;
        rest.remove_prefix(end + 1);
    }
    return std::string(*current) + ":" + std::string(kNoThreadCacheTunable);
}

void run_without_thread_cache(char** argv) {
    const char* current = std::getenv("GLIBC_TUNABLES");
    const auto wanted = tunables_without_thread_cache(
        current ? std::optional<std::string_view>(current) : std::nullopt);
    if (!wanted) return;
    if (setenv("GLIBC_TUNABLES", wanted->c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    std::cerr << "roomwise-server: could not re-execute itself with GLIBC_TUNABLES=" << *wanted
              << " (" << std::strerror(errno) << "); running with glibc's thread cache\n";
}

}  // namespace roomwise::app
