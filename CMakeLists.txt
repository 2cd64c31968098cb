cmake_minimum_required(VERSION 3.22)
project(dexrot VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact reference geometry for dexterous rotations of polygons")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Tests are built only when dexrot is the top-level project (not as a subproject).
option(DEXROT_BUILD_TESTS "Build the property suites and unit tests" ${PROJECT_IS_TOP_LEVEL})
option(DEXROT_BUILD_TOOLS "Build the dexrot command line tool" ON)
option(DEXROT_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(DEXROT_FUZZ "Build the fuzz harnesses as libFuzzer binaries (clang)" OFF)
set(DEXROT_FUZZ_ENGINE "" CACHE STRING
    "Link flags of the fuzzing engine (empty: -fsanitize=fuzzer; OSS-Fuzz passes $LIB_FUZZING_ENGINE)")

# A compiler cache when the machine has one (speeds rebuilds; not required).
find_program(DEXROT_CCACHE ccache)
if(DEXROT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${DEXROT_CCACHE})
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(DEXROT_GMP REQUIRED IMPORTED_TARGET gmp)
pkg_check_modules(DEXROT_MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(Boost 1.74 REQUIRED)

add_subdirectory(core)

if(DEXROT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
endif()

if(DEXROT_BUILD_TESTS OR DEXROT_BUILD_TOOLS OR DEXROT_FUZZ)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CGAL REQUIRED)
  # The library stack above the core (ARCHITECTURE.md): io <- claims <- CLI.
  add_subdirectory(tools/io)
  add_subdirectory(tools/claims)
  add_subdirectory(tools)
  add_subdirectory(tools/python)  # `import dexrot` (pybind11), when pybind11 and Python are found
endif()

if(DEXROT_BUILD_TESTS)
  add_subdirectory(properties)
  add_subdirectory(proofs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/tests/CMakeLists.txt)
    add_subdirectory(core/tests)
  endif()
  # No #include runs up the stack core <- io <- claims <- CLI, no floating
  # point in core/ (ARCHITECTURE.md); the check is also part of the build
  # (target layers, below). layers_check_catches: it reports each kind of
  # upward include and a double in core/ on a scratch tree.
  add_test(NAME layers_clean COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.sh)
  add_test(NAME layers_check_catches
           COMMAND bash -c [=[
             s=$0 w=$1 bad=0; rm -rf "$w"
             mkdir -p "$w/core/include/dexrot" "$w/tools/io" "$w/tools/claims/src"
             bash "$s" "$w" >/dev/null || { echo "FAIL: an empty tree is not clean"; bad=1; }
             expect() {  # FILE LINE: the check fails and names FILE
               mkdir -p "$(dirname "$w/$1")"; echo "$2" >"$w/$1"
               out=$(bash "$s" "$w"); rc=$?
               [ $rc -eq 1 ] && grep -qF "$1" <<<"$out" || { echo "FAIL: not caught: $1: $2 ($out)"; bad=1; }
               rm "$w/$1"
             }
             expect core/include/dexrot/a.hpp '#include "dexrot/io/oracle.hpp"'
             expect core/include/dexrot/a.hpp '#include <nlohmann/json.hpp>'
             expect core/include/dexrot/a.hpp '  #  include "dexrot/claims/claims.hpp"'
             expect core/include/dexrot/b.hpp 'double x = 1;'
             expect core/tests/b_test.cpp 'double x = 1;'
             expect tools/io/a.cpp '#include "dexrot/claims/claims.hpp"'
             expect tools/io/a_test.cpp '#include "verify.hpp"'
             expect tools/claims/src/a.cpp '#include "draw/svg.hpp"'
             expect tools/claims/src/a.cpp '#include <CLI/CLI.hpp>'
             exit $bad]=] ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.sh ${CMAKE_CURRENT_BINARY_DIR}/layers_scratch)
  # An unrelated CMake project finds the installed package (find_package(dexrot), dexrot::core).
  add_test(NAME package_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/consumer/check.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/consumer-test)
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 300)
endif()

add_subdirectory(fuzz)

# An upward #include or floating point in core/ fails the build, not only the tests.
add_custom_target(layers ALL COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.sh ${CMAKE_CURRENT_SOURCE_DIR}
                  COMMENT "Checking the layer stack core <- io <- claims <- CLI (tools/check_layers.sh)" VERBATIM)

if(DEXROT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
