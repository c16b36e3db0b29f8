#pragma once

#include "domain/building.hpp"
#include "domain/open_possibility_learning.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::prediction {

/// The prediction settings a server that learns with `learning` (its slots and the learning
/// formula's pseudo-count k, app::possibility_learning) uses for `building`: the `slot` model's
/// slot length and k, doors grouped by room kind, prior_open the mean of the doors'
/// init_open_possibility. roomwise-server (app::predictor_config_for) and roomwise-whatif
/// both take it from here.
[[nodiscard]] PredictorConfig building_predictor_config(const domain::Building& building,
                                                        const domain::PossibilityLearning& learning);

}  // namespace roomwise::prediction
