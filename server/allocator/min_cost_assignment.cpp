#include "allocator/min_cost_assignment.hpp"

#include <limits>
#include <stdexcept>

namespace roomwise::allocator {

Assignment min_cost_assignment(const CostMatrix& cost) {
    const std::size_t n = cost.rows;
    const std::size_t m = cost.cols;
    if (n > m) throw std::invalid_argument("min_cost_assignment needs rows <= cols");
    Assignment out;
    if (n == 0) return out;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // 1-based potentials u (rows), v (columns); row_of[j] is the row holding column j (0: none).
    std::vector<double> u(n + 1, 0.0);
    std::vector<double> v(m + 1, 0.0);
    std::vector<std::size_t> row_of(m + 1, 0);
    std::vector<std::size_t> way(m + 1, 0);
    for (std::size_t i = 1; i <= n; ++i) {
        // Adds row i along a shortest augmenting path in the reduced costs.
        row_of[0] = i;
        std::size_t j0 = 0;
        std::vector<double> minv(m + 1, kInf);
        std::vector<char> used(m + 1, 0);
        do {
            used[j0] = 1;
            const std::size_t i0 = row_of[j0];
            double delta = kInf;
            std::size_t j1 = 0;
            for (std::size_t j = 1; j <= m; ++j) {
                if (used[j]) continue;
                const double cur = cost.at(i0 - 1, j - 1) - u[i0] - v[j];
                if (cur < minv[j]) {
                    minv[j] = cur;
                    way[j] = j0;
                }
                if (minv[j] < delta) {
                    delta = minv[j];
                    j1 = j;
                }
            }
            for (std::size_t j = 0; j <= m; ++j) {
                if (used[j]) {
                    u[row_of[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
        } while (row_of[j0] != 0);
        do {
            const std::size_t j1 = way[j0];
            row_of[j0] = row_of[j1];
            j0 = j1;
        } while (j0 != 0);
    }
    out.column_of_row.assign(n, 0);
    for (std::size_t j = 1; j <= m; ++j) {
        if (row_of[j] != 0) out.column_of_row[row_of[j] - 1] = j - 1;
    }
    for (std::size_t r = 0; r < n; ++r) out.total += cost.at(r, out.column_of_row[r]);
    return out;
}

}  // namespace roomwise::allocator
