# One folder per area; each registers its own GoogleTest executables with a CTest label.
foreach(area domain world planner allocator db api gateway hostile agent simulator fleet faults security eval import vda5050 flags)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
