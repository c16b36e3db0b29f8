#include "app/background_loop.hpp"

namespace roomwise::app {

BackgroundLoop::BackgroundLoop(const domain::Clock& clock, domain::Duration period,
                               std::function<void()> round) {
    thread_ = std::jthread([&clock, period, round = std::move(round)](std::stop_token stop) {
        while (!stop.stop_requested()) {
            round();
            if (!clock.sleep_for(period, stop)) break;
        }
    });
}

BackgroundLoop::~BackgroundLoop() { stop(); }

void BackgroundLoop::stop() {
    thread_.request_stop();
    if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

}  // namespace roomwise::app
