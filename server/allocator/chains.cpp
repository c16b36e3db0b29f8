#include "allocator/chains.hpp"

#include <limits>
#include <unordered_map>

namespace roomwise::allocator {

ChainSet form_chains(domain::Timestamp now, std::span<const domain::Task> pending,
                     std::span<const domain::TaskId> unfinished_ids,
                     const std::unordered_set<domain::TaskId>& excluded,
                     const std::function<bool(const domain::Task&)>& waive_backoff) {
    constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    const std::size_t n = pending.size();
    ChainSet out;
    out.tasks.reserve(n);

    std::unordered_map<domain::TaskId, std::size_t> index;
    index.reserve(n);
    std::size_t candidates = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& t = pending[i];
        if (t.type != domain::TaskType::kExecute || t.status != domain::TaskStatus::kPending) {
            continue;
        }
        ++candidates;
        index.emplace(t.id, i);
    }
    // Whether a task's earliest_start holds it back (see waive_backoff).
    auto binds = [&](const domain::Task& t) {
        return !(waive_backoff && t.attempts > 0 && waive_backoff(t));
    };
    std::unordered_set<domain::TaskId> unfinished(unfinished_ids.begin(), unfinished_ids.end());

    // Each task's pending dependents: the first one and how many, enough for linear chains.
    std::vector<std::size_t> first_child(n, kNone);
    std::vector<std::uint32_t> child_count(n, 0);
    std::vector<std::size_t> roots;
    roots.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& t = pending[i];
        if (t.type != domain::TaskType::kExecute || t.status != domain::TaskStatus::kPending) {
            continue;
        }
        if (t.earliest_start && *t.earliest_start > now && binds(t) &&
            (!out.next_earliest_start || *t.earliest_start < *out.next_earliest_start)) {
            out.next_earliest_start = t.earliest_start;
        }
        if (!t.dependency) {
            roots.push_back(i);
            continue;
        }
        if (*t.dependency == t.id) continue;  // a task depending on itself can never start
        if (auto it = index.find(*t.dependency); it != index.end()) {
            if (child_count[it->second]++ == 0) first_child[it->second] = i;
            continue;
        }
        // Prerequisite not pending: done if it is no longer unfinished, else held elsewhere.
        if (!unfinished.contains(*t.dependency)) roots.push_back(i);
    }

    auto startable = [&](const domain::Task& t) {
        return !(t.earliest_start && *t.earliest_start > now && binds(t)) &&
               !excluded.contains(t.id);
    };
    std::size_t chained = 0;
    for (std::size_t root : roots) {
        std::size_t cur = root;
        const std::size_t start = out.tasks.size();
        // Length bound: a chain can never be longer than the task list (guards bad data).
        for (std::size_t steps = 0; cur != kNone && steps < n; ++steps) {
            if (!startable(pending[cur])) break;
            out.tasks.push_back(cur);
            cur = child_count[cur] == 1 ? first_child[cur] : kNone;
        }
        if (out.tasks.size() > start) {
            chained += out.tasks.size() - start;
            out.begin.push_back(out.tasks.size());
        }
    }
    out.ineligible = candidates - chained;
    return out;
}

}  // namespace roomwise::allocator
