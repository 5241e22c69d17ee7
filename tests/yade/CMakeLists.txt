# Checks against Yade 2023.02a itself (Debian package yade), skipped (exit 77) where it is not installed.
add_test(NAME "yade: loads wetdem's M(r=...) tables, node values exact"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/load_tables.sh $<TARGET_FILE:wetdem> ${CMAKE_CURRENT_BINARY_DIR}/load_tables)
set_tests_properties("yade: loads wetdem's M(r=...) tables, node values exact" PROPERTIES
  LABELS "comparison;yade" SKIP_RETURN_CODE 77)

# Contacts-only menisci, fusion numbers and volumes per bridge against Yade (issue #15 item 2; crosscheck.sh).
# Needs bench/yade's packing text (WETDEM_BUILD_BENCH).
if(WETDEM_BUILD_BENCH)
add_executable(crosscheck_wetdem crosscheck_wetdem.cpp)
target_link_libraries(crosscheck_wetdem PRIVATE wetdem_yade_bench CLI11::CLI11 wetdem_warnings)
add_test(NAME "yade: contacts-only menisci, per-bridge fusion numbers and volumes"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck.sh $<TARGET_FILE:wetdem> $<TARGET_FILE:crosscheck_wetdem>
          ${CMAKE_CURRENT_BINARY_DIR}/crosscheck)
set_tests_properties("yade: contacts-only menisci, per-bridge fusion numbers and volumes" PROPERTIES
  LABELS "comparison;yade" SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
