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
  add_subdirectory(properties/support)
  add_subdirectory(tools)
  add_subdirectory(tools/python)  # `import dexrot` (pybind11), when pybind11 and Python are found
endif()

if(DEXROT_BUILD_TESTS)
  add_subdirectory(properties)
  add_subdirectory(proofs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/tests/CMakeLists.txt)
    add_subdirectory(core/tests)
  endif()
  # No #include runs up the stack core <- io <- support <- CLI, no floating
  # point in core/ (ARCHITECTURE.md).
  add_test(NAME layers_clean COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.sh)
  # An unrelated CMake project finds the installed package (find_package(dexrot), dexrot::core).
  add_test(NAME package_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/consumer/check.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/consumer-test)
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 300)
endif()

add_subdirectory(fuzz)

if(DEXROT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
