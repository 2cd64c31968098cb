# cmake -D CTEST_FILE=<target>[1]_tests.cmake -P ShortTypedTestNames.cmake
#
# ctest's short names for typed tests (issue 21): RegionsTest.Worked<mpq>.
# gtest_discover_tests (CMake 3.25) names a typed test Suite.Test<TypeParam>
# when the instantiation is numbered, and keeps gtest's whole list line
# (Suite.Test<Suite/mpq.  # TypeParam = boost::multiprecision::number<...>>,
# 300 characters and more) when a name generator names it. Run after the
# discovery (a POST_BUILD command added after gtest_discover_tests), this
# rewrites the generated test file: Suite.Test<Suite/NAME.  # TypeParam = ...>
# becomes Suite.Test<NAME>, in every place the name appears.
if(NOT EXISTS "${CTEST_FILE}")
  message(FATAL_ERROR "ShortTypedTestNames: no ${CTEST_FILE}")
endif()
file(READ "${CTEST_FILE}" content)
string(REGEX REPLACE "<[A-Za-z0-9_]+/([A-Za-z0-9_]+)\\.  # TypeParam = [^]\n]*>(\\]=*\\])" "<\\1>\\2" short "${content}")
if(NOT short STREQUAL content)
  file(WRITE "${CTEST_FILE}" "${short}")
endif()
