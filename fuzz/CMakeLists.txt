# Fuzz harnesses (fuzz/README.md). One body, two shapes:
#  - DEXROT_FUZZ=ON (preset `fuzz`, OSS-Fuzz): each harness is a libFuzzer
#    binary fuzz/fuzz_<harness>, linked with DEXROT_FUZZ_ENGINE (empty:
#    -fsanitize=fuzzer; OSS-Fuzz passes $LIB_FUZZING_ENGINE unchanged);
#    target `dexrot_fuzzers` builds them all.
#  - otherwise, with tests: the same source linked with replay_main.cpp is a
#    ctest test fuzz_replay.<harness> replaying corpus/fuzz/<harness>/; plus
#    the float corpus replay, the float orientation test, float_foil (writes
#    corpus/counterexamples/float.*) and the corpus regeneration check.
set(DEXROT_FUZZ_HARNESSES
    oracle_lines      # the JSON Lines front end on any bytes
    claims_lemmas     # L1, C1.1, L2, C2.1 (corrected, rest), force closure k3/k4
    claims_events     # D1, D2, L3 first_blocked_acute / acute_any_blocked, L5, T.step_angle
    claims_polygon    # S2.3 corrected / not fewer, T.n_bound cycle_length
    claims_gait       # A.four_finger_gait failure_explained
    claims_robust     # T.step_map, T.corrected, T.theorem converses, T.gait_agrees, L5.chain towards_next
    backend_diff      # mpq_rational against cpp_rational and SmallRational, every op
    fast_diff         # SmallRational arithmetic, orientation, motion/track against mpq
    float_diff        # exact against plain double (float_model.hpp)
    draw_input        # dexrot draw's input file (tools/dexrot/draw.hpp)
    verify_args       # dexrot's command line, verify's options (tools/dexrot/cli.hpp)
)
# Harnesses of the command line tool: they link its parse and drawings too.
set(DEXROT_FUZZ_CLI_HARNESSES draw_input verify_args)
if(NOT TARGET dexrot_cli)  # DEXROT_BUILD_TOOLS=OFF
  list(REMOVE_ITEM DEXROT_FUZZ_HARNESSES ${DEXROT_FUZZ_CLI_HARNESSES})
endif()

if(NOT TARGET dexrot::claims)
  return()  # neither tools, tests nor fuzzing: nothing here is built
endif()

# dexrot_float_foil: the core's templates instantiated on double
# (float_kernel.hpp), the one kernel the float foil runs; nothing else.
add_library(dexrot_float_foil STATIC float_kernel.cpp)
target_include_directories(dexrot_float_foil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dexrot_float_foil PUBLIC dexrot::core)

# What the harnesses share (bytes -> instances, findings, the double foil).
add_library(dexrot_fuzz_support STATIC harness.cpp float_model.cpp)
target_include_directories(dexrot_fuzz_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/third_party)  # FuzzedDataProvider.h (LLVM), also for g++ builds
target_link_libraries(dexrot_fuzz_support PUBLIC dexrot::claims dexrot::io PRIVATE dexrot_float_foil)

if(DEXROT_FUZZ)
  if(DEXROT_FUZZ_ENGINE STREQUAL "")
    set(engine -fsanitize=fuzzer)
    # Coverage for the engine in the libraries the harnesses drive (OSS-Fuzz
    # puts -fsanitize=fuzzer-no-link into CXXFLAGS itself). The harnesses and
    # libraries get the sanitizers from CMAKE_CXX_FLAGS (preset `fuzz`).
    foreach(lib dexrot_io dexrot_claims dexrot_fuzz_support dexrot_float_foil dexrot_cli)
      if(TARGET ${lib})
        target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
      endif()
    endforeach()
  else()
    separate_arguments(engine UNIX_COMMAND "${DEXROT_FUZZ_ENGINE}")
  endif()
  add_custom_target(dexrot_fuzzers)
  foreach(h IN LISTS DEXROT_FUZZ_HARNESSES)
    add_executable(fuzz_${h} ${h}.cpp)
    target_link_libraries(fuzz_${h} PRIVATE dexrot_fuzz_support ${engine})
    if(h IN_LIST DEXROT_FUZZ_CLI_HARNESSES)
      target_link_libraries(fuzz_${h} PRIVATE dexrot_cli)
    endif()
    add_dependencies(dexrot_fuzzers fuzz_${h})
  endforeach()
  add_executable(fuzz_seed_queries seed_queries.cpp)
  target_link_libraries(fuzz_seed_queries PRIVATE dexrot::claims)
  add_dependencies(dexrot_fuzzers fuzz_seed_queries)
  return()
endif()

# float_foil: the deterministic writer of corpus/counterexamples/float.*.
add_executable(float_foil float_foil.cpp)
target_link_libraries(float_foil PRIVATE dexrot_fuzz_support)

if(NOT DEXROT_BUILD_TESTS)
  return()
endif()

add_library(dexrot_fuzz_replay_main STATIC replay_main.cpp)
foreach(h IN LISTS DEXROT_FUZZ_HARNESSES)
  add_executable(fuzz_${h} ${h}.cpp)
  target_link_libraries(fuzz_${h} PRIVATE dexrot_fuzz_support dexrot_fuzz_replay_main)
  if(h IN_LIST DEXROT_FUZZ_CLI_HARNESSES)
    target_link_libraries(fuzz_${h} PRIVATE dexrot_cli)
  endif()
  add_test(NAME fuzz_replay.${h} COMMAND fuzz_${h} ${PROJECT_SOURCE_DIR}/corpus/fuzz/${h})
  set_tests_properties(fuzz_replay.${h} PROPERTIES TIMEOUT 300 LABELS fuzz)
endforeach()
add_executable(fuzz_seed_queries seed_queries.cpp)
target_link_libraries(fuzz_seed_queries PRIVATE dexrot::claims)

add_executable(float_replay_test float_replay_test.cpp)
target_link_libraries(float_replay_test PRIVATE dexrot_fuzz_support dexrot::io_testing GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(float_replay_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fuzz)

# The orientation triples of core's exact filter tests defeat the core's
# orientation on double (the hardness of core/tests/orientation_cases.hpp).
add_executable(float_orientation_test float_orientation_test.cpp)
target_include_directories(float_orientation_test PRIVATE ${PROJECT_SOURCE_DIR}/core/tests)
target_link_libraries(float_orientation_test PRIVATE dexrot_float_foil GTest::gtest_main)
gtest_discover_tests(float_orientation_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fuzz)

# Regenerating the counterexample corpus (dexrot verify + float_foil) into a
# temporary folder gives the committed files, byte for byte.
if(TARGET dexrot)
  add_test(NAME corpus_regeneration_clean
           COMMAND bash ${PROJECT_SOURCE_DIR}/tools/regen-corpus.sh --check
                   --dexrot $<TARGET_FILE:dexrot> --float-foil $<TARGET_FILE:float_foil>)
  # ~2.5 min on 2 quiet cores; the timeout leaves room for a loaded machine (it was hit at load 13).
  # COST: ctest starts the costliest tests first (a clean checkout has no
  # timing data, and this one, listed last, ran alone at the end).
  set_tests_properties(corpus_regeneration_clean PROPERTIES TIMEOUT 1200 LABELS corpus COST 1000)
endif()
