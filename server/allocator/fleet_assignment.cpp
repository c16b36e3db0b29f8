#include "allocator/fleet_assignment.hpp"

#include <stdexcept>

#include "allocator/min_cost_assignment.hpp"

namespace roomwise::allocator {
namespace {

/// A pair that must not be chosen: far above any expected cost (robot seconds), still finite
/// for the Hungarian method. It is never forced: the requester has its chains, the others a
/// "none" column each.
constexpr double kForbidden = 1e12;

/// The matrix of `others` (rows) over the chains from `first_chain` on, plus one "none" column
/// per robot at cost 0, with the requester as row 0 when `requester` is not empty.
CostMatrix matrix(std::span<const double> requester,
                  std::span<const std::vector<std::optional<double>>> others,
                  std::size_t first_chain) {
    const std::size_t chains = (requester.empty() ? others.front().size() : requester.size()) -
                               first_chain;
    const std::size_t head = requester.empty() ? 0 : 1;
    CostMatrix m(head + others.size(), chains + others.size(), 0.0);
    for (std::size_t k = 0; k < chains; ++k) {
        if (head) m.at(0, k) = requester[first_chain + k];
        for (std::size_t r = 0; r < others.size(); ++r) {
            const auto& c = others[r][first_chain + k];
            m.at(head + r, k) = c ? *c : kForbidden;
        }
    }
    if (head) {
        for (std::size_t j = chains; j < m.cols; ++j) m.at(0, j) = kForbidden;
    }
    return m;
}

std::vector<std::optional<std::size_t>> chains_of_others(const Assignment& a, std::size_t head,
                                                         std::size_t chains,
                                                         std::size_t first_chain,
                                                         const CostMatrix& m) {
    std::vector<std::optional<std::size_t>> out;
    for (std::size_t r = head; r < a.column_of_row.size(); ++r) {
        const std::size_t col = a.column_of_row[r];
        if (col < chains && m.at(r, col) < kForbidden) {
            out.emplace_back(first_chain + col);
        } else {
            out.emplace_back(std::nullopt);
        }
    }
    return out;
}

}  // namespace

FleetChoice choose_for_requester(std::span<const double> requester,
                                 std::span<const std::vector<std::optional<double>>> others,
                                 double min_gain_s) {
    if (requester.empty()) throw std::invalid_argument("choose_for_requester: no chain");
    for (const auto& row : others) {
        if (row.size() != requester.size()) {
            throw std::invalid_argument("choose_for_requester: a robot's row has another length");
        }
    }
    FleetChoice out;
    if (others.empty()) {
        // Alone, the requester's best is its first chain (today's greedy decision).
        return out;
    }
    const std::size_t chains = requester.size();
    const auto all = matrix(requester, others, 0);
    const auto best = min_cost_assignment(all);
    const std::size_t mine = best.column_of_row.front();
    // The best assignment in which the requester keeps its own best chain 0: the others over
    // the chains after it.
    std::vector<std::optional<std::size_t>> kept_others(others.size());
    double kept_total = requester.front();
    if (chains > 1) {
        const auto rest = matrix({}, others, 1);
        const auto kept = min_cost_assignment(rest);
        kept_total += kept.total;
        kept_others = chains_of_others(kept, 0, chains - 1, 1, rest);
    }
    if (mine != 0 && mine < chains && kept_total - best.total >= min_gain_s) {
        out.chain = mine;
        out.gain_s = kept_total - best.total;
        out.others = chains_of_others(best, 1, chains, 0, all);
        return out;
    }
    out.others = std::move(kept_others);
    return out;
}

}  // namespace roomwise::allocator
