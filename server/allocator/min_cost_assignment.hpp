#pragma once

#include <cstddef>
#include <vector>

namespace roomwise::allocator {

/// A cost matrix, row-major: `rows` x `cols`, cost(r, c) = values[r * cols + c].
struct CostMatrix {
    std::size_t rows = 0;
    std::size_t cols = 0;
    std::vector<double> values;

    CostMatrix(std::size_t r, std::size_t c, double fill = 0.0)
        : rows(r), cols(c), values(r * c, fill) {}
    [[nodiscard]] double& at(std::size_t r, std::size_t c) { return values[r * cols + c]; }
    [[nodiscard]] double at(std::size_t r, std::size_t c) const { return values[r * cols + c]; }
};

/// The rows' columns in a minimum-cost assignment.
struct Assignment {
    std::vector<std::size_t> column_of_row;  ///< one distinct column per row
    double total = 0.0;                      ///< the sum of the assigned costs
};

/// Assigns every row a distinct column at the least total cost (the Hungarian method with
/// potentials, O(rows^2 cols)). Precondition: rows <= cols, finite costs (a pair that must not
/// be chosen gets a large cost). Deterministic: of equal optima, the one the method finds
/// first, the same for the same matrix. Empty rows: an empty assignment.
[[nodiscard]] Assignment min_cost_assignment(const CostMatrix& cost);

}  // namespace roomwise::allocator
