# Unit tests of the exact core: surds, the events of the tracking motion
# (SPEC 3), the candidate blocking regions (SPEC 2, D1/D2) and the exact
# robust-rotation decision (root spans, interval sets, step maps, SPEC 2d),
# the fast exact field SmallRational with its filtered orientation (the
# filter's outward steps are tested in fuzz/float_orientation_test), the
# core's preconditions (errors.hpp), the typed three-way answers (sign.hpp) and
# the multiquadratic field of edge lengths (multiquadratic.hpp).
include(GoogleTest)

foreach(name events_test regions_test survival_test survival_phase_test closed_walks_test friction_test small_rational_test
             errors_test sign_test multiquadratic_test surd_filter_test)
  add_executable(dexrot_${name} ${name}.cpp)
  target_link_libraries(dexrot_${name} PRIVATE dexrot::core GTest::gtest_main)
  gtest_discover_tests(dexrot_${name} DISCOVERY_TIMEOUT 60)
  # Typed tests get ctest's short names, Suite.Test<mpq> (test_support.hpp's
  # FieldNames; cmake/ShortTypedTestNames.cmake says why): after the discovery.
  add_custom_command(TARGET dexrot_${name} POST_BUILD
                     COMMAND ${CMAKE_COMMAND} "-DCTEST_FILE=${CMAKE_CURRENT_BINARY_DIR}/dexrot_${name}[1]_tests.cmake"
                             -P ${PROJECT_SOURCE_DIR}/cmake/ShortTypedTestNames.cmake
                     VERBATIM)
endforeach()
