#pragma once

#include <chrono>

#include "domain/building.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::prediction {

/// The prediction settings a server with `slot_length` slots and prior strength
/// `prior_strength` (the learning formula's pseudo-count k) uses for `building`: the `slot`
/// model's slot length and k, doors grouped by room kind, prior_open the mean of the doors'
/// init_open_possibility. roomwise-server (app::predictor_config_for) and roomwise-whatif
/// both take it from here.
[[nodiscard]] PredictorConfig building_predictor_config(const domain::Building& building,
                                                        std::chrono::minutes slot_length,
                                                        double prior_strength);

}  // namespace roomwise::prediction
