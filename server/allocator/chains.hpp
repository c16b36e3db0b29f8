#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <unordered_set>
#include <vector>

#include "domain/task.hpp"
#include "domain/time.hpp"

namespace roomwise::allocator {

/// Large execute tasks formed from small ones (thesis 3.3.1), stored flat: chain `c` is
/// `tasks[begin[c] .. begin[c + 1])`, indices into the task span given to form_chains,
/// in execution order.
struct ChainSet {
    std::vector<std::size_t> tasks;
    std::vector<std::size_t> begin{0};  ///< size() == chain count + 1

    [[nodiscard]] std::size_t size() const { return begin.size() - 1; }
    [[nodiscard]] std::span<const std::size_t> chain(std::size_t c) const {
        return std::span<const std::size_t>(tasks).subspan(begin[c], begin[c + 1] - begin[c]);
    }
    /// Tasks that are pending execute tasks but in no chain (blocked, not yet startable,
    /// excluded, or behind a cycle).
    std::size_t ineligible = 0;
    /// The earliest `earliest_start` later than `now` among pending tasks, for idle hints.
    std::optional<domain::Timestamp> next_earliest_start;
};

/// Forms the eligible chains in O(n) (hash maps, no per-task allocation).
///
/// Rules (docs/cost-model.md, "Chain forming"):
/// - Only execute tasks with status Pending take part; others in `pending` are ignored.
/// - A chain starts at a root: a pending task without a dependency, or whose dependency is not
///   in `unfinished_ids` (it already RanToCompletion). A task whose dependency is unfinished
///   but not pending (Running on another robot, Error, ...) is not eligible, nor its dependents.
/// - A chain continues to the pending dependent of its last task while there is exactly one;
///   at a branch (two or more pending dependents) the chain ends, and each branch becomes its
///   own chain once the shared prefix has completed.
/// - A task with earliest_start > now, or in `excluded`, ends the chain before it (a root like
///   that yields no chain).
/// - A task already attempted (attempts > 0) for which `waive_backoff(task)` is true is not held
///   back by its earliest_start: after a failure that is the store's back-off (a user's
///   earliest_start had passed when the task was first handed out), and the expected-cost
///   policy times such a retry by its door's predicted reopening instead.
/// Chains appear in the order of their roots in `pending`.
[[nodiscard]] ChainSet form_chains(domain::Timestamp now, std::span<const domain::Task> pending,
                                   std::span<const domain::TaskId> unfinished_ids,
                                   const std::unordered_set<domain::TaskId>& excluded = {},
                                   const std::function<bool(const domain::Task&)>& waive_backoff = {});

}  // namespace roomwise::allocator
