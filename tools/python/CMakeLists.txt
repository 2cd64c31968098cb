# The Python binding (issue 10): `import dexrot` runs the oracle in-process.
# Built when pybind11 and the Python 3 development files are found.
# Off by default under sanitizers (asan, fuzz presets): an instrumented module
# does not load into an uninstrumented python.
set(dexrot_python_default ON)
if(DEXROT_FUZZ OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(dexrot_python_default OFF)
endif()
option(DEXROT_BUILD_PYTHON "Build the Python module dexrot (needs pybind11 and Python 3 development files)"
       ${dexrot_python_default})
if(NOT DEXROT_BUILD_PYTHON)
  return()
endif()

# Debian's pybind11 and pytest belong to /usr/bin/python3: prefer it to a
# python3 found earlier on PATH (e.g. pyenv's) unless the caller chose one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "dexrot: Python binding not built (needs pybind11 and Python 3 development files: pybind11-dev python3-dev)")
  return()
endif()

# The module links the static io library: its code must be position independent.
set_property(TARGET dexrot_io PROPERTY POSITION_INDEPENDENT_CODE ON)
pybind11_add_module(dexrot_python dexrot_module.cpp)
set_target_properties(dexrot_python PROPERTIES OUTPUT_NAME dexrot)
target_link_libraries(dexrot_python PRIVATE dexrot::io)

if(DEXROT_BUILD_TESTS)
  # pytest suite (tests/): `python3 -m pytest` of the interpreter pybind11 built for;
  # DEXROT_BINARY lets it compare with the CLI oracle.
  set(dexrot_cli_binary "")
  if(TARGET dexrot)
    set(dexrot_cli_binary $<TARGET_FILE:dexrot>)
  endif()
  add_test(NAME python_binding
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=$<TARGET_FILE_DIR:dexrot_python> PYTHONDONTWRITEBYTECODE=1
                   DEXROT_BINARY=${dexrot_cli_binary}
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_binding PROPERTIES TIMEOUT 120)
endif()
