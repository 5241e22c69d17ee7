# Run at build time (cmake -P): writes OUT, a header with the source tree's git commit, only when it changed,
# so that `wetdem --version` names the commit it was built from without recompiling on every build.
#   cmake -DSOURCE_DIR=<tree> -DOUT=<header> -P wetdemBuildInfo.cmake
set(commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0 AND head)
    set(commit "${head}")
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} diff --quiet HEAD -- RESULT_VARIABLE dirty
                    ERROR_QUIET)
    if(NOT dirty EQUAL 0)
      string(APPEND commit "-dirty")
    endif()
  endif()
endif()
set(text "#pragma once\n// Generated at build time by cmake/wetdemBuildInfo.cmake.\nnamespace wetdem {\ninline constexpr const char* build_commit = \"${commit}\";\n} // namespace wetdem\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
