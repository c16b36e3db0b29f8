# Benchmarks. Each area's folder registers its executables with roomwise_add_bench(); the custom
# target `bench` builds and runs them all: cmake --build <dir> --target bench
set_property(GLOBAL PROPERTY ROOMWISE_BENCH_TARGETS "")
function(roomwise_add_bench target)
  set_property(GLOBAL APPEND PROPERTY ROOMWISE_BENCH_TARGETS ${target})
endfunction()

add_subdirectory(planner)
foreach(area allocator ingest fleet whatif)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Deferred so that targets registered anywhere in the tree (after bench/ is read) are included.
cmake_language(DEFER DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} CALL roomwise_define_bench_target)
function(roomwise_define_bench_target)
  get_property(benches GLOBAL PROPERTY ROOMWISE_BENCH_TARGETS)
  set(commands "")
  foreach(b IN LISTS benches)
    list(APPEND commands COMMAND $<TARGET_FILE:${b}>)
  endforeach()
  add_custom_target(bench ${commands}
    DEPENDS ${benches}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    USES_TERMINAL
    COMMENT "Running benchmarks: ${benches}")
endfunction()
