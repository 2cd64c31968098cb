# certcheck: an independent checker of robust answers (Python 3 standard
# library; shares no code with the core). Its tests ask the CLI oracle.
if(NOT DEXROT_BUILD_TESTS OR NOT TARGET dexrot)
  return()
endif()
# Debian's pytest belongs to /usr/bin/python3 (as in tools/python).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "dexrot: certcheck tests skipped (no Python 3)")
  return()
endif()
set(certcheck_env ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1)
add_test(NAME certcheck_corpus
         COMMAND ${certcheck_env} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_corpus.py
                 $<TARGET_FILE:dexrot> ${PROJECT_SOURCE_DIR})
add_test(NAME certcheck_tampered
         COMMAND ${certcheck_env} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_tampered.py $<TARGET_FILE:dexrot>)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE certcheck_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(certcheck_no_pytest)
  message(STATUS "dexrot: certcheck_units skipped (no pytest for ${Python3_EXECUTABLE})")
else()
  add_test(NAME certcheck_units
           COMMAND ${certcheck_env} ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_units.py)
endif()
set_tests_properties(certcheck_corpus certcheck_tampered PROPERTIES TIMEOUT 300)
add_test(NAME certcheck_docs
         COMMAND ${certcheck_env} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_docs.py
                 $<TARGET_FILE:dexrot> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/certcheck_docs)
set_tests_properties(certcheck_docs PROPERTIES TIMEOUT 120)
