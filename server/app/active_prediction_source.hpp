#pragma once

#include <memory>
#include <string>

#include "allocator/open_possibility_table.hpp"
#include "prediction/shared_predictor.hpp"
#include "services/door_prediction_source.hpp"

namespace roomwise::app {

/// The lookup the allocator reads, as users see it (ListDoorPredictions): the predictor when
/// there is one (its name, Predictor::uncertainty, describe), else the table ("table", or
/// "oracle" when it holds the ground truth; the uncertainty its Beta posterior sd).
/// The pointees must outlive the result.
[[nodiscard]] std::unique_ptr<services::DoorPredictionSource> make_active_prediction_source(
    const prediction::SharedPredictor* predictor, const allocator::OpenPossibilityTable& table,
    bool oracle);

}  // namespace roomwise::app
