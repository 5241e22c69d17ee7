# Checks against Yade 2023.02a itself (Debian package yade), skipped (exit 77) where it is not installed.
add_test(NAME "yade: loads wetdem's M(r=...) tables, node values exact"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/load_tables.sh $<TARGET_FILE:wetdem> ${CMAKE_CURRENT_BINARY_DIR}/load_tables)
set_tests_properties("yade: loads wetdem's M(r=...) tables, node values exact" PROPERTIES
  LABELS "comparison;yade" SKIP_RETURN_CODE 77)
