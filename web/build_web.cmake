# Runs `npm ci && npm run build` for the dashboard in a folder of the build tree (so the source
# tree gets no node_modules). Called by web/CMakeLists.txt with NPM, SRC, NPM_DIR, OUT, STAMP.
# A failure (e.g. the npm registry unreachable) is reported and leaves no stamp, so the next
# build tries again; it does not fail the build of the server.
file(MAKE_DIRECTORY ${NPM_DIR})
foreach(f package.json package-lock.json build.mjs)
  configure_file(${SRC}/${f} ${NPM_DIR}/${f} COPYONLY)
endforeach()
execute_process(
  COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${NPM_DIR}
  RESULT_VARIABLE ci_rc)
if(NOT ci_rc EQUAL 0)
  message(WARNING "dashboard: 'npm ci' failed (${ci_rc}); the dashboard is not built")
  return()
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env ROOMWISE_WEB_SRC=${SRC} ROOMWISE_WEB_OUT=${OUT}
          ${NPM} run build --silent
  WORKING_DIRECTORY ${NPM_DIR}
  RESULT_VARIABLE build_rc)
if(NOT build_rc EQUAL 0)
  message(WARNING "dashboard: 'npm run build' failed (${build_rc}); the dashboard is not built")
  return()
endif()
file(TOUCH ${STAMP})
