#pragma once

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "predict_eval/door_trace.hpp"
#include "predict_eval/trace_sampling.hpp"
#include "predict_eval/truth_profile.hpp"
#include "prediction/forecast_score.hpp"
#include "prediction/predictor_config.hpp"

namespace roomwise::tools {

/// One evaluation: which days train and test, how the fleet samples, which models.
struct EvalOptions {
    int train_days = 7;  ///< days 0..train_days-1, day 0 = UTC day of the earliest row
    int test_days = 2;   ///< the days after
    SamplingConfig sampling;
    /// false: the models see nothing of the test days (a forecast); true: the test days are
    /// sampled like the training days and each measurement is given to the models as soon as it
    /// was taken, so a prediction at t uses the measurements before t (online use).
    bool test_observe = false;
    std::vector<std::string> models;
    prediction::PredictorConfig predictor;
};

/// A model's scores on one evaluation.
struct ModelResult {
    std::string model;
    prediction::ForecastScore working;  ///< test rows on weekdays 08:00-18:00 UTC
    prediction::ForecastScore all;      ///< every test row
    /// With a truth profile: mean |p_open - truth| over every door x weekday 1-5 x hour 8-17,
    /// each predicted at the middle of its next occurrence after the training days, from the
    /// training measurements only.
    std::optional<double> mae_working;
    /// Predictor::describe of each door right after training ("door N: ...").
    std::vector<std::string> described;
};

struct EvalResult {
    long train_measurements = 0;
    long test_measurements = 0;  ///< given to the models during the test days
    long test_rows = 0;
    long test_rows_working = 0;
    std::optional<double> prior_mae_working;  ///< MAE of the constant prior_open
    std::vector<ModelResult> models;
};

/// Runs every model of `options` on `doors`. Errors: an unknown model or bad config, a trace
/// with no test rows.
[[nodiscard]] absl::StatusOr<EvalResult> evaluate(const std::vector<DoorTrace>& doors,
                                                  const EvalOptions& options,
                                                  const TruthProfile* truth);

}  // namespace roomwise::tools
