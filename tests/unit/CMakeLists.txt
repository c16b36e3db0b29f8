# One folder per area; each registers its own GoogleTest executables with a CTest label.
foreach(area domain prediction world planner allocator services memory app db api gateway agent simulator fleet security vda5050 eval whatif)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
