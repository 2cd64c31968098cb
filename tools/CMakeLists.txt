# dexrot_io: JSON conversions of exact values and the JSON Lines oracle
# (SPEC 4). Shared by the CLI, the corpus tools, the fuzz harnesses and tests.
add_library(dexrot_io STATIC io/json_io.cpp io/oracle.cpp io/ops_containing.cpp io/ops_blocking.cpp io/ops_gait.cpp io/ops_robust.cpp)
add_library(dexrot::io ALIAS dexrot_io)
target_include_directories(dexrot_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io/include>)
target_link_libraries(dexrot_io PUBLIC dexrot::core nlohmann_json::nlohmann_json)

if(DEXROT_BUILD_TOOLS)
  find_package(CLI11 REQUIRED)
  add_executable(dexrot dexrot/main.cpp dexrot/verify.cpp dexrot/draw.cpp)
  target_link_libraries(dexrot PRIVATE dexrot::io dexrot::support CLI11::CLI11)
  install(TARGETS dexrot)
endif()

if(DEXROT_BUILD_TESTS)
  add_executable(oracle_test io/oracle_test.cpp)
  target_link_libraries(oracle_test PRIVATE dexrot::io GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(oracle_test DISCOVERY_TIMEOUT 60)
  # dexrot draw: SVG pictures of queries and of every corpus entry.
  add_executable(draw_test dexrot/draw_test.cpp dexrot/draw.cpp)
  target_link_libraries(draw_test PRIVATE dexrot::io GTest::gtest_main)
  target_compile_definitions(draw_test PRIVATE DEXROT_CORPUS_DIR="${PROJECT_SOURCE_DIR}/corpus")
  gtest_discover_tests(draw_test DISCOVERY_TIMEOUT 60)
  # regions, reach, decide, gait, containing_triangles through the oracle.
  add_executable(ops_blocking_test io/ops_blocking_test.cpp)
  target_link_libraries(ops_blocking_test PRIVATE dexrot::io GTest::gtest_main)
  gtest_discover_tests(ops_blocking_test DISCOVERY_TIMEOUT 60)
  # The main job end to end on a small budget: every reading gets a verdict
  # (exit 0), the table and the report files are written.
  add_test(NAME verify_smoke
           COMMAND bash -c "set -eo pipefail; \"$0\" verify -n 200 -q --report \"$1\" | tee \"$1.table\"; grep -q 'printed_R | fails .*\\*\\*fails' \"$1.table\"; test -s \"$1/report.json\""
                   $<TARGET_FILE:dexrot> ${CMAKE_CURRENT_BINARY_DIR}/verify_smoke)
endif()
