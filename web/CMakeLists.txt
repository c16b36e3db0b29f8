# The dashboard: TypeScript bundled by esbuild (from the npm registry) into <build>/web, which
# roomwise-server serves at / (ROOMWISE_WEB_DIR). Its wire types are generated from
# proto/roomwise/v1 (ts-proto) and main.ts is type-checked against them (tsc). Without npm the
# dashboard is skipped and the server runs without it; a failed `npm ci` (no registry) is a
# warning, a failed generation, type check or bundle is a build error.
find_program(ROOMWISE_NPM npm)
set(ROOMWISE_WEB_OUT ${PROJECT_BINARY_DIR}/web/dist)
if(NOT ROOMWISE_NPM)
  message(STATUS "npm not found: the dashboard (web/) is not built; the server runs without it")
else()
  # Outside <build>/web: that folder is served, node_modules must not be.
  set(npm_dir ${PROJECT_BINARY_DIR}/web-npm)
  set(web_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/package.json
    ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs
    ${CMAKE_CURRENT_SOURCE_DIR}/index.html
    ${CMAKE_CURRENT_SOURCE_DIR}/style.css
    ${CMAKE_CURRENT_SOURCE_DIR}/src/main.ts)
  # The dashboard's wire types are generated from the API's protos (web/build.mjs).
  file(GLOB api_protos ${PROJECT_SOURCE_DIR}/proto/roomwise/v1/*.proto)
  find_program(ROOMWISE_PROTOC protoc REQUIRED)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web.stamp
    COMMAND ${CMAKE_COMMAND} -DNPM=${ROOMWISE_NPM} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
            -DNPM_DIR=${npm_dir} -DOUT=${ROOMWISE_WEB_OUT}
            -DSTAMP=${CMAKE_CURRENT_BINARY_DIR}/web.stamp
            -DPROTO_DIR=${PROJECT_SOURCE_DIR}/proto -DGOOGLEAPIS_DIR=${GOOGLEAPIS_DIR}
            -DPROTOC=${ROOMWISE_PROTOC}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/build_web.cmake
    DEPENDS ${web_sources} ${api_protos} ${CMAKE_CURRENT_SOURCE_DIR}/build_web.cmake
    COMMENT "Building the dashboard (npm ci; types from the protos, tsc, esbuild) into ${ROOMWISE_WEB_OUT}"
    VERBATIM)
  add_custom_target(roomwise_web ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/web.stamp)
endif()

# The real-browser test (Debian's chromium driven by playwright-core); skipped when absent.
if(ROOMWISE_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/e2e-browser/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/e2e-browser ${PROJECT_BINARY_DIR}/tests/e2e-browser)
endif()
