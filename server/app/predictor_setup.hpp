#pragma once

#include <memory>

#include "absl/status/statusor.h"
#include "app/config.hpp"
#include "db/measurement_repository.hpp"
#include "domain/building.hpp"
#include "prediction/predictor_config.hpp"
#include "prediction/shared_predictor.hpp"

namespace roomwise::app {

/// The prediction settings the server's config implies: slot length and prior strength of the
/// `slot` model from --slot-minutes and --prior-strength, doors grouped by room kind, prior_open
/// the mean of the doors' init_open_possibility.
[[nodiscard]] prediction::PredictorConfig predictor_config_for(const Config& config,
                                                               const domain::Building& building);

/// The start of the measurements a predictor is rebuilt from: --predictor-history-days before
/// `now`; nullopt (all of them) for 0.
[[nodiscard]] std::optional<domain::Timestamp> predictor_history_start(const Config& config,
                                                                       domain::Timestamp now);

/// The model effective_predictor(config) names, rebuilt from the stored measurements since
/// predictor_history_start(config, now); nullptr for "table" (the allocator reads the thesis's
/// table). Errors: an unknown name or a bad setting; --oracle with a predictor other
/// than table; the database.
[[nodiscard]] absl::StatusOr<std::unique_ptr<prediction::SharedPredictor>> make_shared_predictor(
    const Config& config, const domain::Building& building,
    db::MeasurementRepository& measurements, domain::Timestamp now);

}  // namespace roomwise::app
