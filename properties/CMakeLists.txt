# Property suites (RapidCheck + GoogleTest). Case counts: DEXROT_CASES
# (default 200 per claim in ctest) and RapidCheck's own RC_PARAMS.
include(GoogleTest)

add_library(dexrot_rc_main STATIC rc_main.cpp)
target_link_libraries(dexrot_rc_main PUBLIC GTest::gtest rapidcheck dexrot::claims)

function(dexrot_property name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dexrot::claims dexrot::io_testing dexrot_rc_main rapidcheck)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

dexrot_property(claims_test)
dexrot_property(generators_test)
dexrot_property(backend_diff_test)
dexrot_property(corpus_replay_test)
dexrot_property(containing_test)
dexrot_property(robust_certificate_test)
dexrot_property(grip_closed_form_test)
