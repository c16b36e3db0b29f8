# The server's components, inner to outer: domain -> {prediction} -> {world, planner, allocator} -> db -> api -> app.
foreach(component domain prediction world planner allocator db services security api gateway app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
