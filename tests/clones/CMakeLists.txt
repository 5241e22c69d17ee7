# Target clones (model/core/target_clones.hpp): every function the model's sources mark with a clones macro
# has its baseline clone (and a resolver) in the library the build made, with either compiler. Clang 14
# silently compiles a marked definition once, for the first clone's instruction set, if an earlier
# declaration lacks the macro: a library that faults on a CPU without AVX-512, though every other test passes
# on one with it. Where the macros are empty (not x86-64 Linux with GCC or Clang) the check is skipped.
find_program(WETDEM_NM nm)
add_test(NAME "clones: every marked kernel has its baseline clone"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_clones.sh $<TARGET_FILE:wetdem_model> ${PROJECT_SOURCE_DIR}/model
                 "${WETDEM_NM}" ${CMAKE_SYSTEM_PROCESSOR} ${CMAKE_SYSTEM_NAME})
set_tests_properties("clones: every marked kernel has its baseline clone" PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
