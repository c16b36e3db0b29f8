# Door-state prediction (docs/prediction.md): the Predictor seam and its models. Pure core:
# domain and Abseil only.
add_library(roomwise_prediction
  auto_model.cpp
  building_predictor_config.cpp
  concentration_estimate.cpp
  constant_model.cpp
  forecast_score.cpp
  periodic_model.cpp
  persistence_model.cpp
  pooled_model.cpp
  predictor.cpp
  predictor_config.cpp
  predictor_factory.cpp
  shared_predictor.cpp
  slot_model.cpp
  auto_model.hpp
  building_predictor_config.hpp
  concentration_estimate.hpp
  constant_model.hpp
  forecast_score.hpp
  forgetting.hpp
  periodic_model.hpp
  persistence_model.hpp
  pooled_model.hpp
  predictor.hpp
  predictor_config.hpp
  predictor_factory.hpp
  shrinkage.hpp
  shared_predictor.hpp
  slot_model.hpp
)
target_include_directories(roomwise_prediction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_prediction
  PUBLIC roomwise::domain absl::status absl::statusor
  PRIVATE roomwise::warnings absl::str_format absl::strings)
add_library(roomwise::prediction ALIAS roomwise_prediction)
