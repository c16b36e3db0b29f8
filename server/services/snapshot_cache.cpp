#include "services/snapshot_cache.hpp"

#include <tuple>

namespace roomwise::services {

SnapshotCache::SnapshotCache(Sources sources, std::chrono::milliseconds max_age)
    : sources_(std::move(sources)), max_age_(max_age) {}

bool SnapshotCache::usable(std::uint64_t version, Time started, std::uint64_t want, Time asked,
                           std::optional<Time> not_before) const {
    return version >= want && started + max_age_ >= asked && (!not_before || started >= *not_before);
}

SnapshotCache::Loaded SnapshotCache::get(std::optional<Time> not_before) {
    std::unique_lock lock(mu_);
    // Read the version before the time: a change counted after this read is newer than the
    // request, and a load starting after it sees everything counted before.
    const std::uint64_t want = sources_.version();
    const Time asked = sources_.now();
    if (latest_ && usable(latest_->version, latest_->started, want, asked, not_before)) {
        ++shared_;
        return latest_->result.get();
    }
    for (const auto& load : in_flight_) {
        if (usable(load.version, load.started, want, asked, not_before)) {
            ++shared_;
            auto result = load.result;
            lock.unlock();
            return result.get();  // rethrows the loader's exception
        }
    }
    std::promise<Loaded> promise;
    auto it = in_flight_.insert(in_flight_.end(), Load{want, asked, promise.get_future().share()});
    ++loads_;
    lock.unlock();
    try {
        Loaded loaded{std::make_shared<const domain::AllocationSnapshot>(sources_.load()), asked};
        promise.set_value(loaded);
        lock.lock();
        // Newer means a later version, then a later start (versions grow in start order; a
        // coarse clock can give two loads the same start).
        if (!latest_ || std::tie(latest_->version, latest_->started) <= std::tie(it->version, it->started)) {
            latest_ = *it;
        }
        in_flight_.erase(it);
        return loaded;
    } catch (...) {
        if (!lock.owns_lock()) lock.lock();
        in_flight_.erase(it);
        lock.unlock();
        promise.set_exception(std::current_exception());
        throw;
    }
}

std::uint64_t SnapshotCache::loads() const {
    std::lock_guard lock(mu_);
    return loads_;
}

std::uint64_t SnapshotCache::shared() const {
    std::lock_guard lock(mu_);
    return shared_;
}

}  // namespace roomwise::services
