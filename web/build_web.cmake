# Runs `npm ci && npm run build` for the dashboard in a folder of the build tree (so the source
# tree gets no node_modules). Called by web/CMakeLists.txt with NPM, SRC, NPM_DIR, OUT, STAMP,
# PROTO_DIR, GOOGLEAPIS_DIR, PROTOC. A failed `npm ci` (e.g. the npm registry unreachable) is
# reported and leaves no stamp, so the next build tries again; it does not fail the build of the
# server. A failed build (the types generated from the protos, the type check, the bundle) is
# an error: the dashboard's code no longer matches the API.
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
          ROOMWISE_PROTO_DIR=${PROTO_DIR} ROOMWISE_GOOGLEAPIS_DIR=${GOOGLEAPIS_DIR}
          ROOMWISE_PROTOC=${PROTOC} ${NPM} run build --silent
  WORKING_DIRECTORY ${NPM_DIR}
  RESULT_VARIABLE build_rc)
if(NOT build_rc EQUAL 0)
  message(FATAL_ERROR "dashboard: 'npm run build' failed (${build_rc}): the types generated from "
                      "proto/roomwise/v1, the type check of web/src/main.ts or the bundle")
endif()
file(TOUCH ${STAMP})
