# Fault injection (issue #17, docs/faults.md), label `faults`: full disk, kill and resume, corrupt snapshots
# and tables, refused arguments, concurrent verify, signals and timeouts. Each case asserts the exit code, the
# message, and that no earlier good file was damaged (tests/faults/lib.sh). A case that needs root (the
# size-limited tmpfs) is skipped with its reason otherwise (exit 77 -> ctest "Skipped").
add_executable(wetdem_fault_tool fault_tool.cpp)
target_link_libraries(wetdem_fault_tool PRIVATE hdf5::hdf5 wetdem_warnings)

foreach(script full_disk kill_resume checkpoint_resume corrupt_inputs arguments verify_faults verify_resume signals)
  add_test(NAME "faults: ${script}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:wetdem>
                   $<TARGET_FILE:wetdem_fault_tool> ${CMAKE_CURRENT_BINARY_DIR}/work-${script}
                   ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties("faults: ${script}" PROPERTIES LABELS faults SKIP_RETURN_CODE 77 TIMEOUT 120
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endforeach()
