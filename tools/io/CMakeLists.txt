# dexrot_io: JSON conversions of exact values and the JSON Lines oracle
# (SPEC 4). Shared by the CLI, the corpus tools, the fuzz harnesses and tests.
add_library(dexrot_io STATIC json_io.cpp oracle.cpp grip_query.cpp ops_containing.cpp ops_blocking.cpp ops_gait.cpp ops_robust.cpp budget.cpp ops_friction.cpp)
add_library(dexrot::io ALIAS dexrot_io)
target_include_directories(dexrot_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dexrot_io PUBLIC dexrot::core nlohmann_json::nlohmann_json)

if(DEXROT_BUILD_TESTS)
  # What the oracle-level tests share (tests/include/dexrot/io/testing.hpp):
  # asking the oracle, answers' errors and values, fixtures, corpus files.
  add_library(dexrot_io_testing INTERFACE)
  add_library(dexrot::io_testing ALIAS dexrot_io_testing)
  target_include_directories(dexrot_io_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/tests/include)
  target_link_libraries(dexrot_io_testing INTERFACE dexrot::io GTest::gtest)
  target_compile_definitions(dexrot_io_testing INTERFACE DEXROT_CORPUS_DIR="${PROJECT_SOURCE_DIR}/corpus")
  include(GoogleTest)
  add_executable(oracle_test oracle_test.cpp)
  target_link_libraries(oracle_test PRIVATE dexrot::io_testing GTest::gtest_main)
  gtest_discover_tests(oracle_test DISCOVERY_TIMEOUT 60)
  # The fast path of motion and track (grip_query.hpp) against the JSON path.
  add_executable(grip_query_test grip_query_test.cpp)
  target_link_libraries(grip_query_test PRIVATE dexrot::io_testing GTest::gtest_main)
  gtest_discover_tests(grip_query_test DISCOVERY_TIMEOUT 60)
  # regions, reach, decide, gait, containing_triangles through the oracle.
  add_executable(ops_blocking_test ops_blocking_test.cpp)
  target_link_libraries(ops_blocking_test PRIVATE dexrot::io_testing GTest::gtest_main)
  gtest_discover_tests(ops_blocking_test DISCOVERY_TIMEOUT 60)
  # frictional force_closure and critical_friction through the oracle.
  add_executable(ops_friction_test ops_friction_test.cpp)
  target_link_libraries(ops_friction_test PRIVATE dexrot::io_testing GTest::gtest_main)
  gtest_discover_tests(ops_friction_test DISCOVERY_TIMEOUT 60)
endif()
