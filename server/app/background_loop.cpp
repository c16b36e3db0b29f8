#include "app/background_loop.hpp"

namespace roomwise::app {

BackgroundLoop::BackgroundLoop(std::chrono::milliseconds period, std::function<void()> round) {
    thread_ = std::thread([this, period, round = std::move(round)] {
        std::unique_lock lock(mu_);
        while (!stopping_) {
            lock.unlock();
            round();
            lock.lock();
            cv_.wait_for(lock, period, [this] { return stopping_; });
        }
    });
}

BackgroundLoop::~BackgroundLoop() { stop(); }

void BackgroundLoop::stop() {
    {
        std::lock_guard lock(mu_);
        stopping_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

}  // namespace roomwise::app
