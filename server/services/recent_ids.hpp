#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace roomwise::services {

/// The last `capacity` distinct ids added (e.g. one robot's measurement ids, to store a resent
/// measurement once), in one buffer allocated at the first add and never grown: a long-running
/// server's memory does not creep up with the ids it has seen. The std::set plus std::deque
/// it replaces allocated a node per id until it held `capacity` of them: ~56 bytes per id, so
/// with 220 robots streaming 260 measurements a second it grew ~0.9 MiB a minute for a quarter
/// of an hour (docs/benchmarks.md, soak). Lookups scan the buffer (capacity 1024: ~1 µs).
/// Not thread-safe.
class RecentIds {
public:
    explicit RecentIds(std::size_t capacity);

    [[nodiscard]] bool contains(std::uint64_t id) const;

    /// Adds `id` unless it is remembered; when full, the oldest id is forgotten. Returns whether
    /// it was added.
    bool add(std::uint64_t id);

    [[nodiscard]] std::size_t size() const { return ring_.size(); }
    [[nodiscard]] std::size_t capacity() const { return capacity_; }

private:
    std::size_t capacity_;
    std::vector<std::uint64_t> ring_;  ///< insertion order from next_ once full
    std::size_t next_ = 0;             ///< the oldest slot, overwritten by the next add when full
};

}  // namespace roomwise::services
