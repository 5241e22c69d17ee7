# The Python module `wetdem` (pybind11): python/wetdem/__init__.py (the front) and the compiled _wetdem.
# Optional: without pybind11 (Debian: pybind11-dev) or a Python with its headers (python3-dev) it is skipped
# with a message. Debian's /usr/bin/python3 is preferred, where apt's python3-numpy lives; pick another with
# -DPython_EXECUTABLE=... . Built into <build>/python/wetdem (PYTHONPATH=<build>/python), installed by
# `cmake --install` into <prefix>/lib/python3.X/site-packages/wetdem (with --prefix ~/.local: the user's
# site-packages, importable without PYTHONPATH).
option(WETDEM_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev, python3-numpy)" ON)
if(NOT WETDEM_BUILD_PYTHON)
  return()
endif()
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the wetdem module is built for")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "wetdem: Python module skipped (needs pybind11-dev and python3-dev: apt-get install "
                 "pybind11-dev python3-dev python3-numpy)")
  return()
endif()
message(STATUS "wetdem: Python module for ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")

set(module_dir ${CMAKE_CURRENT_BINARY_DIR}/wetdem)
pybind11_add_module(wetdem_python MODULE NO_EXTRAS module.cpp) # NO_EXTRAS: no LTO (slow links; GNU ld with Clang)
set_target_properties(wetdem_python PROPERTIES OUTPUT_NAME _wetdem LIBRARY_OUTPUT_DIRECTORY ${module_dir}
                      INSTALL_RPATH "$ORIGIN/../../..")
target_include_directories(wetdem_python PRIVATE ${PROJECT_BINARY_DIR}/cli/generated)
target_link_libraries(wetdem_python PRIVATE wetdem::model hdf5::hdf5 wetdem_warnings)
add_dependencies(wetdem_python wetdem_build_info)
configure_file(wetdem/__init__.py ${module_dir}/__init__.py COPYONLY)

set(WETDEM_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the wetdem Python package, relative to the prefix")
install(TARGETS wetdem_python LIBRARY DESTINATION ${WETDEM_PYTHON_INSTALL_DIR}/wetdem)
install(FILES wetdem/__init__.py DESTINATION ${WETDEM_PYTHON_INSTALL_DIR}/wetdem)

# Tests: the module against the CLI on the same scenes (python/tests/test_wetdem.py), pytest where installed.
if(NOT WETDEM_BUILD_TESTS)
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE no_numpy OUTPUT_QUIET ERROR_QUIET)
if(no_numpy)
  message(STATUS "wetdem: Python tests skipped: ${Python_EXECUTABLE} has no numpy (apt-get install python3-numpy)")
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
set(cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli-runs)
foreach(scene random-psd1 lattice-simple-cubic packing-file)
  add_test(NAME "python: cli run ${scene}"
           COMMAND $<TARGET_FILE:wetdem> run ${PROJECT_SOURCE_DIR}/examples/${scene}.toml --out ${cli_out} --quiet)
  set_tests_properties("python: cli run ${scene}" PROPERTIES LABELS unit FIXTURES_SETUP wetdem_python_cli_runs)
endforeach()
if(no_pytest)
  set(runner ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_wetdem.py)
else()
  set(runner ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_wetdem.py)
endif()
add_test(NAME "python: module against the CLI" COMMAND ${runner})
set_tests_properties("python: module against the CLI" PROPERTIES LABELS unit
  FIXTURES_REQUIRED wetdem_python_cli_runs
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};WETDEM_EXE=$<TARGET_FILE:wetdem>;WETDEM_CLI_OUT=${cli_out};WETDEM_SOURCE=${PROJECT_SOURCE_DIR}")
# OpenMP wait policy: PASSIVE unless the user set one (python/wetdem/__init__.py), as the runtime reports it
# (the CLI's check, tests/cli/openmp_wait_policy.sh, run through the module).
add_test(NAME "python: OpenMP wait policy passive unless set"
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/cli/openmp_wait_policy.sh python ${Python_EXECUTABLE}
          ${PROJECT_SOURCE_DIR}/examples/lattice-simple-cubic.toml ${CMAKE_CURRENT_BINARY_DIR}/openmp_wait_policy)
set_tests_properties("python: OpenMP wait policy passive unless set" PROPERTIES LABELS unit
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
# The example script end to end, without matplotlib if it is absent (it then says so and skips the figure).
add_test(NAME "python: examples/swcc.py" COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/swcc.py
         ${CMAKE_CURRENT_BINARY_DIR}/example-run)
set_tests_properties("python: examples/swcc.py" PROPERTIES LABELS unit
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MPLBACKEND=Agg"
  PASS_REGULAR_EXPRESSION "van Genuchten: alpha [0-9.e-]+ 1/Pa")
