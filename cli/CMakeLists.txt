# The `wetdem` executable: one subcommand per file in commands/, each registering itself (commands/registry.hpp).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(wetdem main.cpp signals.cpp openmp_wait_policy.cpp ${command_sources})
target_include_directories(wetdem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The git commit for `wetdem --version` (cli/version_text.hpp), refreshed on every build, rewritten if changed.
add_custom_target(wetdem_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/wetdemBuildInfo.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.hpp)
add_dependencies(wetdem wetdem_build_info)
target_link_libraries(wetdem PRIVATE wetdem::model CLI11::CLI11 nlohmann_json::nlohmann_json wetdem_warnings)
if(TARGET wetdem_verification)
  target_link_libraries(wetdem PRIVATE wetdem_verification)
endif()
