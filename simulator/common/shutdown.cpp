#include "common/shutdown.hpp"

#include <atomic>
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <thread>

namespace roomwise::common {
namespace {

// The handler only sets a lock-free flag; a watcher thread turns it into a notification,
// since condition variables are not async-signal-safe.
std::atomic<bool> g_signalled{false};
std::atomic<bool> g_stop{false};
std::mutex g_mu;
std::condition_variable g_cv;

extern "C" void on_signal(int /*sig*/) { g_signalled.store(true); }

}  // namespace

void Shutdown::install_signal_handlers() {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::thread([] {
        while (!g_signalled.load() && !g_stop.load()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        request_stop();
    }).detach();
}

bool Shutdown::requested() { return g_stop.load(); }

void Shutdown::request_stop() {
    {
        std::lock_guard lock(g_mu);
        g_stop.store(true);
    }
    g_cv.notify_all();
}

bool Shutdown::wait_for(std::chrono::milliseconds d) {
    std::unique_lock lock(g_mu);
    return g_cv.wait_for(lock, d, [] { return g_stop.load(); });
}

}  // namespace roomwise::common
