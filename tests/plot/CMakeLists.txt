# `wetdem plot` and `wetdem fit --curve`: the files they write, looked into (tests/plot/check_outputs.sh), and
# their bad-input messages. Each check requires its command's run through a ctest fixture. Plots never gate a
# result; these tests gate the commands.
set(dir ${CMAKE_CURRENT_BINARY_DIR})
set(golden ${PROJECT_SOURCE_DIR}/reference/golden/psd-study-small)
set(check sh ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.sh)

# wetdem_plot_step(<name> FIXTURE <f> [REQUIRES <f>] COMMAND <args...>): a step of a chain, labelled unit
function(wetdem_plot_step name)
  cmake_parse_arguments(T "" "FIXTURE;REQUIRES" "COMMAND" ${ARGN})
  add_test(NAME "plot: ${name}" COMMAND ${T_COMMAND})
  set_tests_properties("plot: ${name}" PROPERTIES LABELS unit)
  if(T_FIXTURE)
    set_tests_properties("plot: ${name}" PROPERTIES FIXTURES_SETUP ${T_FIXTURE})
  endif()
  if(T_REQUIRES)
    set_tests_properties("plot: ${name}" PROPERTIES FIXTURES_REQUIRED ${T_REQUIRES})
  endif()
endfunction()

wetdem_plot_step(fit-curve FIXTURE ux_fit_curve COMMAND $<TARGET_FILE:wetdem> fit --model vg
                 ${golden}/psd1-n500.csv --curve ${dir}/vg-curve.csv --curve-points 101)
wetdem_plot_step(fit-curve-check REQUIRES ux_fit_curve
                 COMMAND ${check} curve ${dir}/vg-curve.csv ${golden}/psd1-n500.csv 101)
wetdem_plot_step(svg-overlay FIXTURE ux_plot_svg COMMAND $<TARGET_FILE:wetdem> plot ${golden}/psd1-n500.csv
                 ${golden}/psd4-n500.csv --out ${dir}/overlay.svg)
wetdem_plot_step(svg-overlay-check REQUIRES ux_plot_svg COMMAND ${check} svg ${dir}/overlay.svg psd4-n500)
wetdem_plot_step(png-fit FIXTURE ux_plot_png REQUIRES ux_fit_curve COMMAND $<TARGET_FILE:wetdem> plot
                 ${golden}/psd1-n500.csv ${dir}/vg-curve.csv --label DEM --label "VG fit" --out ${dir}/fit.png)
wetdem_plot_step(png-fit-check REQUIRES ux_plot_png COMMAND ${check} png ${dir}/fit.png)
wetdem_plot_step(svg-stress-kPa FIXTURE ux_plot_kpa COMMAND $<TARGET_FILE:wetdem> plot ${golden}/psd1-n500.csv
                 --y suction_stress_kPa --out ${dir}/stress.svg)
wetdem_plot_step(svg-stress-kPa-check REQUIRES ux_plot_kpa COMMAND ${check} svg ${dir}/stress.svg "suction stress (kPa)")

wetdem_cli_test(unknown-column RC 2 ERR "psd1-n500.csv: no column 'nonsense'.*columns: suction_Pa" PREFIX plot
  ARGS plot ${golden}/psd1-n500.csv --y nonsense --out ${dir}/never.svg)
wetdem_cli_test(bad-extension RC 2 ERR "--out .*never.pdf.*allowed: .png, .svg" PREFIX plot
  ARGS plot ${golden}/psd1-n500.csv --out ${dir}/never.pdf)
wetdem_cli_test(missing-file RC 2 ERR "no-such.csv" PREFIX plot ARGS plot ${dir}/no-such.csv --out ${dir}/never.svg)
wetdem_cli_test(version RC 0 OUT "wetdem [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit [0-9a-f]+(-dirty)?, (gcc|clang) [0-9]"
  ARGS --version)
