# Catch2 tests, one executable per component, discovered into ctest with tier labels:
#   unit, verification (a model against its own closed form), validation (against data), heavy (paper sizes).
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(wetdem_catch_main OBJECT catch_main.cpp)
target_link_libraries(wetdem_catch_main PUBLIC Catch2::Catch2)

# wetdem_add_catch_test(<name> LABELS <labels...> SOURCES <files...> [LIBS <libs...>])
function(wetdem_add_catch_test name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE wetdem_catch_main wetdem::model wetdem_warnings ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS "${T_LABELS}")
endfunction()

# wetdem_cli_test(<name> RC <code> [OUT <regex on stdout>] [ERR <regex on stderr>] [PREFIX <p>] ARGS <args...>)
# registers "<p>: <name>" (p = cli by default): runs `wetdem ARGS` and checks its exit code and output
# (tests/cli/check_command.cmake). Defined here so that every component folder can use it.
function(wetdem_cli_test name)
  cmake_parse_arguments(T "" "RC;OUT;ERR;PREFIX" "ARGS" ${ARGN})
  if(NOT DEFINED T_PREFIX)
    set(T_PREFIX cli)
  endif()
  set(defs -DRC=${T_RC})
  if(DEFINED T_OUT)
    list(APPEND defs "-DOUT=${T_OUT}")
  endif()
  if(DEFINED T_ERR)
    list(APPEND defs "-DERR=${T_ERR}")
  endif()
  string(REPLACE ";" "|" args "${T_ARGS}")
  add_test(NAME "${T_PREFIX}: ${name}" COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:wetdem>" "-DARGS=${args}"
           ${defs} -P ${PROJECT_SOURCE_DIR}/tests/cli/check_command.cmake)
  set_tests_properties("${T_PREFIX}: ${name}" PROPERTIES LABELS unit)
endfunction()

foreach(component closedform bridge dem scene capillary hydraulics io verification cli plot install fuzz crosscompiler faults yade slurm clones)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
