#include "whatif/strategy.hpp"

#include <cmath>
#include <cstdlib>

#include "absl/strings/str_cat.h"

namespace roomwise::whatif {

absl::StatusOr<domain::CostModel> weights_for(const std::string& strategy,
                                              const domain::CostModel& defaults) {
    domain::CostModel m = defaults;
    if (strategy == "aware" || strategy == "oracle" || strategy == "state-oracle") return m;
    if (strategy == "blind") {
        m.execute.possibility = 0.0;
        m.door.possibility = 0.0;
        m.thresholds.gather_enabled = false;
        return m;
    }
    if (strategy == "nearest") {
        m.execute = {1.0, 0.0, 0.0, 0.0, 1000000.0};
        m.thresholds.gather_enabled = false;
        return m;
    }
    if (strategy.rfind("sweep-p", 0) == 0) {
        const std::string value = strategy.substr(7);
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (!value.empty() && end != nullptr && *end == '\0' && std::isfinite(v)) {
            m.execute.possibility = v;
            return m;
        }
    }
    return absl::InvalidArgumentError(absl::StrCat(
        "unknown strategy '", strategy, "' (aware, blind, nearest, oracle, state-oracle or sweep-pN)"));
}

}  // namespace roomwise::whatif
