# Cross-compiler determinism (issue #21): the same scenes built by two compilers give the same outputs, bit for
# bit, on 1 and 2 threads. The peer binary is the other compiler's wetdem (ci/test.sh builds GCC in
# build/release and Clang in build/clang); where it does not exist the test is skipped with its reason.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(_peer_default ${PROJECT_SOURCE_DIR}/build/clang/cli/wetdem)
else()
  set(_peer_default ${PROJECT_SOURCE_DIR}/build/release/cli/wetdem)
endif()
set(WETDEM_PEER_WETDEM ${_peer_default} CACHE FILEPATH "wetdem built by the other compiler (cross-compiler test)")
add_test(NAME "cross-compiler: outputs equal bit for bit"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh $<TARGET_FILE:wetdem> ${WETDEM_PEER_WETDEM}
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties("cross-compiler: outputs equal bit for bit" PROPERTIES LABELS "unit;cross-compiler"
                     SKIP_RETURN_CODE 77)
