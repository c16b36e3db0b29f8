#include "services/recent_ids.hpp"

namespace roomwise::services {

RecentIds::RecentIds(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

bool RecentIds::contains(std::uint64_t id) const {
    // No early exit: the compiler vectorises the whole scan.
    bool found = false;
    for (const auto x : ring_) found |= x == id;
    return found;
}

bool RecentIds::add(std::uint64_t id) {
    if (contains(id)) return false;
    if (ring_.capacity() < capacity_) ring_.reserve(capacity_);
    if (ring_.size() < capacity_) {
        ring_.push_back(id);
        return true;
    }
    ring_[next_] = id;
    next_ = (next_ + 1) % capacity_;
    return true;
}

}  // namespace roomwise::services
