#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "simulator/workload.hpp"

namespace roomwise::sim {

/// Submits the workload on its own thread, in arrival order, so that a slow server (a loaded
/// machine at a high clock speed) delays submissions but never stalls the door broadcasts of the
/// simulator's loop, and no arrival is lost (the evaluation needs every strategy to get the same
/// tasks). The destructor submits what is queued only until `stop()`; then it drops the rest.
class SubmissionQueue {
public:
    explicit SubmissionQueue(std::function<void(const Submission&)> submit)
        : submit_(std::move(submit)), worker_([this] { run(); }) {}
    SubmissionQueue(const SubmissionQueue&) = delete;
    SubmissionQueue& operator=(const SubmissionQueue&) = delete;
    ~SubmissionQueue() { stop(); }

    void push(std::vector<Submission> batch) {
        if (batch.empty()) return;
        {
            std::lock_guard lock(mu_);
            for (auto& s : batch) queue_.push_back(std::move(s));
        }
        cv_.notify_one();
    }

    /// Submissions waiting for the server.
    [[nodiscard]] std::size_t backlog() const {
        std::lock_guard lock(mu_);
        return queue_.size();
    }

    void stop() {
        {
            std::lock_guard lock(mu_);
            stopping_ = true;
        }
        cv_.notify_one();
        if (worker_.joinable()) worker_.join();
    }

private:
    void run() {
        std::unique_lock lock(mu_);
        while (true) {
            cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
            if (stopping_) return;
            Submission s = std::move(queue_.front());
            queue_.pop_front();
            lock.unlock();
            submit_(s);
            lock.lock();
        }
    }

    std::function<void(const Submission&)> submit_;
    mutable std::mutex mu_;
    std::condition_variable cv_;
    std::deque<Submission> queue_;
    bool stopping_ = false;
    std::thread worker_;  // last: starts after the members it uses
};

}  // namespace roomwise::sim
