# Symbolic proofs: exact identities in Q(t, ...) computed by the core's own
# templates over a small rational-function field (proofs/README.md).
#   cmake --build build/release --target dexrot_proofs
#   ctest --test-dir build/release -L proofs
include(GoogleTest)

# The symbolic algebra (header-only): Poly, Frac, helpers.
add_library(dexrot_symbolic INTERFACE)
add_library(dexrot::symbolic ALIAS dexrot_symbolic)
target_include_directories(dexrot_symbolic INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dexrot_symbolic INTERFACE dexrot::core)

add_executable(dexrot_proofs
  algebra_test.cpp
  lemma1_test.cpp
  corollary11_test.cpp
  lemma2_test.cpp
  step_map_test.cpp
  blocked_kinematics_test.cpp
  model_consistency_test.cpp)
target_link_libraries(dexrot_proofs PRIVATE dexrot::symbolic GTest::gtest_main)
gtest_discover_tests(dexrot_proofs TEST_PREFIX "proofs." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS proofs TIMEOUT 120)
