add_test(NAME eval_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/eval_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(eval_e2e PROPERTIES LABELS e2e TIMEOUT 420 RUN_SERIAL TRUE)
# The fast engine through roomwise-eval: one process, no fixed ports (label unit).
add_test(NAME eval_fast
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/eval_fast_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(eval_fast PROPERTIES LABELS unit TIMEOUT 300)
# roomwise-eval-metrics learning reads the active model (tests/integration/eval/eval_learning_test.sh).
add_test(NAME eval_learning_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/eval_learning_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(eval_learning_e2e PROPERTIES LABELS e2e TIMEOUT 180)
