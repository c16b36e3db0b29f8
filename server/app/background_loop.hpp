#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace roomwise::app {

/// Runs `round` on its own thread at once and then every `period` of wall time until stopped
/// (the server's housekeeping). stop() wakes the wait and joins; the destructor stops.
class BackgroundLoop {
public:
    BackgroundLoop(std::chrono::milliseconds period, std::function<void()> round);
    ~BackgroundLoop();
    BackgroundLoop(const BackgroundLoop&) = delete;
    BackgroundLoop& operator=(const BackgroundLoop&) = delete;

    /// Ends the loop after the round running now, if any. Idempotent.
    void stop();

private:
    std::mutex mu_;
    std::condition_variable cv_;
    bool stopping_ = false;
    std::thread thread_;
};

}  // namespace roomwise::app
