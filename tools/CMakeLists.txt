find_package(nlohmann_json REQUIRED)
# The results documents of roomwise-eval (one per run), shared by the metrics tool (real fleet)
# and roomwise-whatif (fast engine), so the report reads both.
add_library(roomwise_eval_results eval_results/run_results.cpp eval_results/run_results.hpp)
target_include_directories(roomwise_eval_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roomwise_eval_results PUBLIC nlohmann_json::nlohmann_json
  PRIVATE roomwise::warnings)
add_library(roomwise::eval_results ALIAS roomwise_eval_results)

add_executable(roomwise_status roomwise_status.cpp)
set_target_properties(roomwise_status PROPERTIES OUTPUT_NAME roomwise-status)
target_link_libraries(roomwise_status PRIVATE roomwise::proto roomwise::flags roomwise::sim_common
  roomwise::domain roomwise::eval_results roomwise::warnings)

add_executable(roomwise_eval_metrics roomwise_eval_metrics.cpp)
set_target_properties(roomwise_eval_metrics PROPERTIES OUTPUT_NAME roomwise-eval-metrics)
target_link_libraries(roomwise_eval_metrics PRIVATE roomwise::proto roomwise::db roomwise::flags
  roomwise::eval_results nlohmann_json::nlohmann_json roomwise::warnings)

# roomwise-predict-eval (docs/prediction.md): the door-state models on door traces. Its parts
# are a library so tests/unit/prediction can reach them.
add_library(roomwise_predict_eval_core
  predict_eval/door_trace.cpp
  predict_eval/evaluation.cpp
  predict_eval/trace_sampling.cpp
  predict_eval/truth_profile.cpp
  predict_eval/door_trace.hpp
  predict_eval/evaluation.hpp
  predict_eval/trace_sampling.hpp
  predict_eval/truth_profile.hpp
)
target_include_directories(roomwise_predict_eval_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roomwise_predict_eval_core
  PUBLIC roomwise::prediction absl::status absl::statusor
  PRIVATE roomwise::warnings absl::strings)
add_library(roomwise::predict_eval_core ALIAS roomwise_predict_eval_core)

add_executable(roomwise_predict_eval roomwise_predict_eval.cpp)
set_target_properties(roomwise_predict_eval PROPERTIES OUTPUT_NAME roomwise-predict-eval)
target_link_libraries(roomwise_predict_eval PRIVATE roomwise::predict_eval_core roomwise::flags
  absl::strings absl::str_format roomwise::warnings)

# roomwise-import (docs/api.md, "Importing door history"): trace files into ImportMeasurements.
add_executable(roomwise_import roomwise_import.cpp)
set_target_properties(roomwise_import PROPERTIES OUTPUT_NAME roomwise-import)
target_link_libraries(roomwise_import PRIVATE roomwise::predict_eval_core roomwise::proto roomwise::flags
  roomwise::warnings)
