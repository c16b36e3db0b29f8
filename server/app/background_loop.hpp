#pragma once

#include <functional>
#include <thread>

#include "domain/clock.hpp"

namespace roomwise::app {

/// Runs `round` on its own thread at once and then `period` of `clock`'s time after each round
/// ends, until stopped (the server's housekeeping). It waits on the clock (Clock::sleep_until),
/// so a ManualClock drives it in tests; the server gives it the wall clock. stop() interrupts
/// the wait and joins; the destructor stops. `clock` must outlive the loop.
class BackgroundLoop {
public:
    BackgroundLoop(const domain::Clock& clock, domain::Duration period, std::function<void()> round);
    ~BackgroundLoop();
    BackgroundLoop(const BackgroundLoop&) = delete;
    BackgroundLoop& operator=(const BackgroundLoop&) = delete;

    /// Ends the loop after the round running now, if any. Idempotent.
    void stop();

private:
    std::jthread thread_;
};

}  // namespace roomwise::app
