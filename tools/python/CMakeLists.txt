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
# Link-time optimisation by CMake's own IPO (-flto=auto on g++: the LTO jobs
# follow the make/ninja jobserver) instead of pybind11's plain -flto, which
# made lto-wrapper warn "using serial compilation" at every link (issue 21).
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT dexrot_python_ipo OUTPUT dexrot_python_ipo_output LANGUAGES CXX)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ${dexrot_python_ipo})
endif()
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
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=$<TARGET_FILE_DIR:dexrot_python>:${CMAKE_CURRENT_SOURCE_DIR}
                   PYTHONDONTWRITEBYTECODE=1
                   DEXROT_BINARY=${dexrot_cli_binary}
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_binding PROPERTIES TIMEOUT 120)

  # Issue 21, pip install: `pip install --no-build-isolation ./tools/python`
  # into a fresh venv (Debian's setuptools and wheel through
  # --system-site-packages, --no-index: offline), building the target in this
  # tree (DEXROT_CMAKE_BUILD_DIR, so nothing is compiled twice), then the
  # pytest suite against the installed module, from outside the source tree
  # and without PYTHONPATH.
  add_test(NAME python_pip_install
           COMMAND bash -c [=[
             set -e; src=$0 w=$1 build=$2 cli=$3
             rm -rf "$w"; mkdir -p "$w"
             ${PYTHON:-/usr/bin/python3} -m venv --system-site-packages "$w/venv"
             env -u PYTHONPATH DEXROT_CMAKE_BUILD_DIR="$build" PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 \
               "$w/venv/bin/python" -m pip install -q --no-build-isolation --no-deps "$src" >"$w/pip.log" 2>&1 ||
               { cat "$w/pip.log"; exit 1; }
             rm -rf "$src/build" "$src"/*.egg-info
             cd "$w"
             env -u PYTHONPATH "$w/venv/bin/python" -c "import dexrot, dexrot_reference, sys; assert dexrot.__file__.startswith(sys.prefix), dexrot.__file__; print('installed:', dexrot.__file__)"
             env -u PYTHONPATH PYTHONDONTWRITEBYTECODE=1 DEXROT_BINARY="$cli" \
               "$w/venv/bin/python" -m pytest -q -p no:cacheprovider "$src/tests"]=]
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pip_install ${PROJECT_BINARY_DIR}
                   "${dexrot_cli_binary}")
  set_tests_properties(python_pip_install PROPERTIES TIMEOUT 300 ENVIRONMENT PYTHON=${Python3_EXECUTABLE})
endif()
