# Unit tests of the exact core: surds, the events of the tracking motion
# (SPEC 3) and the candidate blocking regions (SPEC 2, D1/D2).
include(GoogleTest)

foreach(name events_test regions_test)
  add_executable(dexrot_${name} ${name}.cpp)
  target_link_libraries(dexrot_${name} PRIVATE dexrot::core GTest::gtest_main)
  gtest_discover_tests(dexrot_${name} DISCOVERY_TIMEOUT 60)
endforeach()
