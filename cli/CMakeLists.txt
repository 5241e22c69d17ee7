# The `wetdem` executable: one subcommand per file in commands/, each registering itself (commands/registry.hpp).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(wetdem main.cpp signals.cpp ${command_sources})
target_include_directories(wetdem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wetdem PRIVATE wetdem::model CLI11::CLI11 nlohmann_json::nlohmann_json wetdem_warnings)
if(TARGET wetdem_verification)
  target_link_libraries(wetdem PRIVATE wetdem_verification)
endif()
