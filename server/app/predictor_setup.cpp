#include "app/predictor_setup.hpp"

#include <vector>

#include "absl/strings/str_cat.h"
#include "prediction/building_predictor_config.hpp"
#include "prediction/predictor_factory.hpp"
#include "spdlog/spdlog.h"

namespace roomwise::app {

prediction::PredictorConfig predictor_config_for(const Config& config,
                                                 const domain::Building& building) {
    return prediction::building_predictor_config(building, possibility_learning(config));
}

std::optional<domain::Timestamp> predictor_history_start(const Config& config,
                                                        domain::Timestamp now) {
    if (config.predictor_history_days <= 0) return std::nullopt;
    return now - std::chrono::days(config.predictor_history_days);
}

absl::StatusOr<std::unique_ptr<prediction::SharedPredictor>> make_shared_predictor(
    const Config& config, const domain::Building& building,
    db::MeasurementRepository& measurements, domain::Timestamp now) {
    const auto name = effective_predictor(config, config.oracle);
    if (name == "table") return std::unique_ptr<prediction::SharedPredictor>{};
    if (config.oracle) {
        return absl::InvalidArgumentError(absl::StrCat(
            "setting 'oracle' allocates with the ground truth through the table; it needs "
            "predictor table, got '",
            name, "'"));
    }
    auto model = prediction::make_predictor(name, predictor_config_for(config, building));
    if (!model.ok()) return model.status();
    // The stored measurements are the source of truth; the model is rebuilt from those of the
    // history window (older ones would weigh little and cost start-up time, about 40 us each).
    db::MeasurementFilter since;
    since.measured_since = predictor_history_start(config, now);
    std::vector<domain::Measurement> all;
    std::string token;
    do {
        auto page = measurements.list_measurements(since, 5000, token);
        if (!page.ok()) return page.status();
        all.insert(all.end(), page->measurements.begin(), page->measurements.end());
        token = page->next_page_token;
    } while (!token.empty());
    auto shared = std::make_unique<prediction::SharedPredictor>(std::move(*model));
    shared->rebuild(all);
    spdlog::info("predictor {} rebuilt from {} measurements ({})", shared->name(), all.size(),
                 config.predictor_history_days > 0
                     ? absl::StrCat("the last ", config.predictor_history_days, " days")
                     : std::string("all of them"));
    return shared;
}

}  // namespace roomwise::app
