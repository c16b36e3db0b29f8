# The server's components, inner to outer (docs/architecture.md): domain -> services/ports ->
# {prediction, world, allocator} -> services; planner and db implement the ports; api -> app wire.
foreach(component domain services/ports memory prediction world planner allocator db services security api gateway app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
