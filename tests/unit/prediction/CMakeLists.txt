include(GoogleTest)
add_executable(roomwise_prediction_tests
  concentration_estimate_test.cpp
  forecast_score_test.cpp
  models_test.cpp
  predict_eval_test.cpp
  predictor_rebuild_test.cpp
  shared_predictor_test.cpp
)
target_link_libraries(roomwise_prediction_tests PRIVATE roomwise::prediction
  roomwise::predict_eval_core roomwise::warnings GTest::gtest GTest::gtest_main)
gtest_discover_tests(roomwise_prediction_tests PROPERTIES LABELS unit)

# The tom door split of docs/prediction.md through the real tool. The file is outside the
# repository (../shared); a missing file is a failure (exit 2), never a skip.
set(ROOMWISE_TOM_DOOR ${CMAKE_SOURCE_DIR}/../shared/data/doors/tom_door_2013_min.txt)
set(tom_split --trace ${ROOMWISE_TOM_DOOR} --offset-s 345600 --train-days 7 --test-days 2)
# Online (the robots keep measuring every 10 min on the test days): the issue's target.
add_test(NAME predict_eval_tom_online
  COMMAND roomwise_predict_eval ${tom_split} --sample dense --every-min 10 --test-observe
    --assert-model auto --assert-brier-max 0.11 --assert-error-max 0.05 --assert-beats-constant)
# Forecast from the training week alone, dense and robot-like: never worse than a constant.
add_test(NAME predict_eval_tom_forecast
  COMMAND roomwise_predict_eval ${tom_split} --sample dense --every-min 10
    --assert-model auto --assert-beats-constant)
add_test(NAME predict_eval_tom_robot
  COMMAND roomwise_predict_eval ${tom_split} --sample robot --seed 1
    --assert-model auto --assert-beats-constant)
add_test(NAME predict_eval_tom_robot_online
  COMMAND roomwise_predict_eval ${tom_split} --sample robot --seed 1 --test-observe
    --assert-model auto --assert-beats-constant)
set_tests_properties(predict_eval_tom_online predict_eval_tom_forecast predict_eval_tom_robot
  predict_eval_tom_robot_online PROPERTIES LABELS unit)
