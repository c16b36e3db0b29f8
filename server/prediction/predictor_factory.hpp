#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "prediction/predictor.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::prediction {

/// The model names make_predictor knows: auto (the default), slot, pooled, periodic,
/// persistence, constant.
[[nodiscard]] const std::vector<std::string>& predictor_names();

/// The default model's name ("auto").
[[nodiscard]] inline std::string_view default_predictor_name() { return "auto"; }

/// Builds the model called `name` from `config`. Errors: an unknown name (the message lists the
/// known ones), or a config that fails validate() (the message names the field and its value).
[[nodiscard]] absl::StatusOr<std::unique_ptr<Predictor>> make_predictor(
    std::string_view name, const PredictorConfig& config);

}  // namespace roomwise::prediction
