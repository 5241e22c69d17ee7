wetdem_add_catch_test(test_io_snapshot LABELS unit SOURCES test_snapshot.cpp)
wetdem_add_catch_test(test_io_curve_diff LABELS unit SOURCES test_curve_diff.cpp)
wetdem_add_catch_test(test_io_suction_curve_csv LABELS unit SOURCES test_suction_curve_csv.cpp)
wetdem_add_catch_test(test_io_packing_import LABELS unit SOURCES test_packing_import.cpp)

# VTKHDF output read back by VTK's own reader: registered only where VTK's Python module (Debian's
# python3-vtk9, not a build dependency) is installed.
execute_process(COMMAND /usr/bin/python3 -c "import vtk; assert hasattr(vtk, 'vtkHDFReader')"
                RESULT_VARIABLE vtk_missing OUTPUT_QUIET ERROR_QUIET)
if(vtk_missing EQUAL 0)
  add_test(NAME "io: VTKHDF read by VTK's vtkHDFReader"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vtkhdf.py $<TARGET_FILE:wetdem>
                   ${CMAKE_CURRENT_SOURCE_DIR}/sc-d0.2.toml ${CMAKE_CURRENT_BINARY_DIR}/vtkhdf 64 192)
  set_tests_properties("io: VTKHDF read by VTK's vtkHDFReader" PROPERTIES LABELS unit)
else()
  message(STATUS "VTK's Python module not found: the VTKHDF read-back test is not registered")
endif()

# The same files opened by ParaView (pvpython) by their extensions, the suctions as time values; skipped
# (exit 77) where pvpython is absent.
add_test(NAME "io: ParaView opens the VTKHDF series with the suctions as time"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_paraview.sh $<TARGET_FILE:wetdem>
                 ${CMAKE_CURRENT_SOURCE_DIR}/sc-d0.2.toml ${CMAKE_CURRENT_BINARY_DIR}/paraview 64 192)
set_tests_properties("io: ParaView opens the VTKHDF series with the suctions as time" PROPERTIES LABELS unit
                     SKIP_RETURN_CODE 77)

# wetdem swcc-diff (cli/commands/swcc_diff.cpp) on hand-made curves: exact binary fractions, so the printed
# deviations are exact (saturation 0.0625 at 10 kPa, suction stress 50 Pa = 25 % at 1 kPa).
set(d ${CMAKE_CURRENT_SOURCE_DIR}/data)
wetdem_cli_test(swcc-diff-csv RC 0 PREFIX io
  OUT "saturation,3,0.0625,[0-9.e-]+,0.5,.*,10000.suction_stress_Pa,3,50,[0-9.e-]+,0.25,[0-9.e-]+,2,0,1000"
  ARGS swcc-diff ${d}/swcc-result.csv ${d}/swcc-reference.csv)
wetdem_cli_test(swcc-diff-json RC 0 PREFIX io OUT "\"saturation\": \\{.*\"max_abs\": 0.0625"
  ARGS swcc-diff ${d}/swcc-result.csv ${d}/swcc-reference.csv --json)
wetdem_cli_test(swcc-diff-missing-row RC 2 PREFIX io ERR "swcc-reference.csv:5: column 'suction_Pa'.*matches 0 rows"
  ARGS swcc-diff ${d}/swcc-short.csv ${d}/swcc-reference.csv)
wetdem_cli_test(swcc-diff-unknown-column RC 2 PREFIX io ERR "porosity"
  ARGS swcc-diff ${d}/swcc-result.csv ${d}/swcc-reference.csv --columns porosity)
wetdem_cli_test(swcc-diff-bad-tolerance RC 2 PREFIX io ERR "key tolerance"
  ARGS swcc-diff ${d}/swcc-result.csv ${d}/swcc-reference.csv --key-tolerance -1)
wetdem_cli_test(run-timing RC 0 PREFIX io OUT "wrote .*sc-d0.2.csv"
  ARGS run ${CMAKE_CURRENT_SOURCE_DIR}/sc-d0.2.toml --out ${CMAKE_CURRENT_BINARY_DIR}/timing --quiet
       --timing ${CMAKE_CURRENT_BINARY_DIR}/timing/sc-d0.2.timing.json)
