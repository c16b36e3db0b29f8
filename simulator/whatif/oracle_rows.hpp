#pragma once

#include <vector>

#include "domain/open_possibility.hpp"
#include "simulator/ground_truth.hpp"

namespace roomwise::whatif {

/// The oracle's table rows: the truth as one-hour slots whose prior is the truth, as the
/// server loads the truth file under --oracle (app::as_open_possibilities).
[[nodiscard]] std::vector<domain::OpenPossibility> oracle_rows(const std::vector<sim::TruthRow>& truth);

}  // namespace roomwise::whatif
