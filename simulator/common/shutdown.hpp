#pragma once

#include <chrono>

namespace roomwise::common {

/// Process-wide stop request set by SIGINT/SIGTERM (or request_stop()).
class Shutdown {
public:
    /// Install the SIGINT/SIGTERM handlers (once, from main).
    static void install_signal_handlers();
    [[nodiscard]] static bool requested();
    static void request_stop();
    /// Sleep up to `d` (wall), returning early (true) when a stop was requested.
    static bool wait_for(std::chrono::milliseconds d);
};

}  // namespace roomwise::common
