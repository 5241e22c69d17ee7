# The verification harness: Catch2 unit tests of its parts, and every case of cases/ as two ctest tests,
#   "case-run: NAME"      wetdem verify --step run     (fixture setup)
#   "case-compare: NAME"  wetdem verify --step compare (requires the run; fails on a failed gated comparison;
#                         bands and exact goldens, the bitwise goldens left to the next)
#   "case-bitwise: NAME"  the case's bitwise goldens (label bitwise; skipped, exit 77, on another toolchain)
# labelled with the case's label (verification | validation | comparison), for tier = "full" or "study" heavy, and
# for tier = "study" also study. Cases are found
# at configure time (adding a case folder re-runs cmake's configure step on the next build).
wetdem_add_catch_test(test_verification LABELS unit
  SOURCES test_csv_reference.cpp test_case_spec.cpp test_compare.cpp test_report.cpp test_report_model.cpp test_golden.cpp
          test_ensemble.cpp test_outcome_json.cpp test_case_expansion.cpp
  LIBS wetdem_verification)

set(case_out ${CMAKE_BINARY_DIR}/verify-ctest)
file(GLOB case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*/case.toml)
foreach(case_file IN LISTS case_files)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${case_file})
  get_filename_component(case_dir ${case_file} DIRECTORY)
  get_filename_component(case_name ${case_dir} NAME)
  file(STRINGS ${case_file} tier_line REGEX "^tier[ \t]*=")
  file(STRINGS ${case_file} label_line REGEX "^label[ \t]*=")
  string(REGEX MATCH "\"([a-z]+)\"" _ "${tier_line}")
  set(case_tier ${CMAKE_MATCH_1})
  string(REGEX MATCH "\"([a-z]+)\"" _ "${label_line}")
  set(case_labels ${CMAKE_MATCH_1})
  if(NOT case_tier MATCHES "^(fast|full|study)$" OR NOT case_labels MATCHES "^(verification|validation|comparison)$")
    message(FATAL_ERROR "${case_file}: needs tier = \"fast\"|\"full\"|\"study\" and label = \"verification\"|\"validation\"|\"comparison\" "
                        "(found '${tier_line}', '${label_line}')")
  endif()
  if(case_tier STREQUAL "full" OR case_tier STREQUAL "study")
    list(APPEND case_labels heavy)
  endif()
  if(case_tier STREQUAL "study")
    list(APPEND case_labels study)
  endif()
  set(verify $<TARGET_FILE:wetdem> verify --root ${PROJECT_SOURCE_DIR} --out ${case_out} --case ${case_name})
  # A full- or study-tier case takes minutes to hours: a plain `ctest` (no preset, no label filter) skips it
  # (exit 77) unless WETDEM_HEAVY_TESTS=1, which the `full` test preset sets (`ctest --preset full -L heavy`).
  if(case_tier STREQUAL "full" OR case_tier STREQUAL "study")
    set(verify sh ${CMAKE_CURRENT_SOURCE_DIR}/heavy_guard.sh ${case_tier} ${verify})
  endif()
  add_test(NAME "case-run: ${case_name}" COMMAND ${verify} --step run)
  add_test(NAME "case-compare: ${case_name}" COMMAND ${verify} --step compare --bitwise skip)
  set_tests_properties("case-run: ${case_name}" "case-compare: ${case_name}" PROPERTIES SKIP_RETURN_CODE 77)
  set_tests_properties("case-run: ${case_name}" PROPERTIES FIXTURES_SETUP "case-${case_name}" LABELS "${case_labels}")
  # The compare and bitwise steps take the case's output lock (verify.cpp lock_output, not waiting): ctest must
  # not run them at the same time under -j.
  set_tests_properties("case-compare: ${case_name}" PROPERTIES FIXTURES_REQUIRED "case-${case_name}"
                       LABELS "${case_labels}" RESOURCE_LOCK "case-out-${case_name}")
  # The bitwise goldens of a random packing (compare bitwise = true): compared only on the toolchain that
  # recorded them, skipped with the reason elsewhere (exit 77, SKIP_RETURN_CODE), never failed for that.
  file(STRINGS ${case_file} bitwise_lines REGEX "^bitwise[ \t]*=[ \t]*true")
  if(bitwise_lines)
    add_test(NAME "case-bitwise: ${case_name}" COMMAND ${verify} --step compare --bitwise only)
    set_tests_properties("case-bitwise: ${case_name}" PROPERTIES FIXTURES_REQUIRED "case-${case_name}"
                         LABELS "bitwise;${case_labels}" SKIP_RETURN_CODE 77
                         RESOURCE_LOCK "case-out-${case_name}")
  endif()
endforeach()

# The exit codes of `wetdem verify` end to end, on fixture roots in roots/ (check_command.cmake of tests/cli).

set(roots ${CMAKE_CURRENT_SOURCE_DIR}/roots)
set(cli_out ${CMAKE_BINARY_DIR}/verify-cli-tests)
wetdem_cli_test(gated-failure PREFIX verify-cli RC 1 OUT "c: FAIL" ERR "fail: v @ k=2 in r.csv: ours 4.5, reference 4"
  ARGS verify --root ${roots}/failing --out ${cli_out}/failing)
wetdem_cli_test(reported-deviation PREFIX verify-cli RC 0 OUT "c: reported"
  ARGS verify --root ${roots}/reported --out ${cli_out}/reported)
wetdem_cli_test(bad-spec PREFIX verify-cli RC 2 ERR "typo/case.toml:11: key 'compare\\[1\\]\\.gates': unknown key"
  ARGS verify --root ${roots}/bad-spec --out ${cli_out}/bad-spec)
wetdem_cli_test(nan-reference PREFIX verify-cli RC 2 ERR "r.csv:6: column 'v': 'nan': NaN"
  ARGS verify --root ${roots}/nan-reference --out ${cli_out}/nan-reference)
wetdem_cli_test(unknown-case PREFIX verify-cli RC 2 ERR "--case nope: no such case"
  ARGS verify --root ${roots}/failing --case nope --out ${cli_out}/unknown)
wetdem_cli_test(bad-root PREFIX verify-cli RC 2 ERR "--root /nonexistent"
  ARGS verify --root /nonexistent --out ${cli_out}/bad-root)
wetdem_cli_test(compare-before-run PREFIX verify-cli RC 2 ERR "run step record"
  ARGS verify --root ${roots}/reported --step compare --out ${cli_out}/no-run)
wetdem_cli_test(reference-show-nan PREFIX verify-cli RC 2 ERR "NaN" ARGS reference show ${roots}/nan-reference/reference/r.csv)
wetdem_cli_test(reference-show PREFIX verify-cli RC 0 OUT "provenance: closed-form"
  ARGS reference show ${PROJECT_SOURCE_DIR}/reference/closedform/cubic-d0.2mm.csv)
wetdem_cli_test(reference-curve-bad-points PREFIX verify-cli RC 2 ERR "--points = 1"
  ARGS reference closed-form --packing cubic --diameter 2e-4 --suction-min 100 --suction-max 1e5 --points 1)
wetdem_cli_test(reference-critical-both-sizes PREFIX verify-cli RC 2 ERR "not both"
  ARGS reference critical --packing cubic --diameter 2e-4 --radius 1e-4)
# --from an output folder without the case: bad input before anything in the root is touched.
wetdem_cli_test(reference-update-from-missing-run PREFIX verify-cli RC 2 ERR "--from .*: no folder .*/c "
  ARGS reference update --root ${roots}/reported --case c --from ${cli_out}/no-such-run)
wetdem_cli_test(reference-update-from-and-out PREFIX verify-cli RC 2 ERR "--out excludes --from"
  ARGS reference update --root ${roots}/reported --case c --from ${cli_out}/a --out ${cli_out}/b)
wetdem_cli_test(jobs-gated-failure PREFIX verify-cli RC 1 OUT "c: run ok.*c: FAIL"
  ARGS verify --root ${roots}/failing --jobs 2 --out ${cli_out}/jobs-failing)

# The stability checker of cases/stability-extremes-lattice must catch what it is there to catch.
set(checker ${PROJECT_SOURCE_DIR}/cases/stability-extremes-lattice/check_curves.sh)
set(checker_files ${CMAKE_CURRENT_SOURCE_DIR}/roots/stability-checker)
add_test(NAME "verify-cli: stability-checker-bad-curve"
         COMMAND ${CMAKE_COMMAND} -DEXE=sh "-DARGS=${checker}|${cli_out}/checks-bad.csv|bad=${checker_files}/bad.csv"
                 -DRC=1 "-DERR=column 2 = .nan..*Sr rises from 0.2 to 0.3.*suction stress -1 Pa < 0" -P ${PROJECT_SOURCE_DIR}/tests/cli/check_command.cmake)
add_test(NAME "verify-cli: stability-checker-good-curve"
         COMMAND ${CMAKE_COMMAND} -DEXE=sh "-DARGS=${checker}|${cli_out}/checks-good.csv|good=${checker_files}/good.csv"
                 -DRC=0 -P ${PROJECT_SOURCE_DIR}/tests/cli/check_command.cmake)
set_tests_properties("verify-cli: stability-checker-bad-curve" "verify-cli: stability-checker-good-curve"
                     PROPERTIES LABELS unit)

# The table law refuses radius ratios above its table's ratio_max (cases/stability-extremes-random's wide PSD,
# d_max/d_min = 20, from that case's snapshot): a clear InputError, exit 2, naming the ratio and the limit.
# A small table (4 nodes per axis, ratio_max 10, r Su / gamma 1e-3-1e6: the range covers the scene, so the
# ratio is what is refused); its accuracy does not matter here.
set(table_dir ${CMAKE_CURRENT_BINARY_DIR}/stability-random)
set(SNAPSHOT ${case_out}/stability-extremes-random/prepare-wide-psd.h5)
set(TABLE ${table_dir}/ratio-max-10.h5)
configure_file(roots/stability-random/wide-psd-table.toml.in ${table_dir}/wide-psd-table.toml @ONLY)
wetdem_cli_test(stability-random-table-file PREFIX verify-cli RC 0 OUT "wrote .*ratio-max-10.h5"
  ARGS bridge-table --out ${TABLE} --ratio-max 10 --ratio-nodes 4 --suction-nodes 4 --gap-nodes 4
       --suction-min 1e-3 --suction-max 1e6 --rupture-refinement 1)
wetdem_cli_test(stability-random-table-ratio PREFIX verify-cli RC 2
  ERR "table law radius ratio r_large / r_small = 1[0-9.]+: must be <= the table's ratio_max 10"
  ARGS run ${table_dir}/wide-psd-table.toml --out ${table_dir} --quiet)
set_tests_properties("verify-cli: stability-random-table-file" PROPERTIES FIXTURES_SETUP stability-random-table)
set_tests_properties("verify-cli: stability-random-table-ratio" PROPERTIES
                     FIXTURES_REQUIRED "case-stability-extremes-random;stability-random-table")

# The speed/accuracy driver (cases/speed-accuracy-study/study.sh) refuses a grid it cannot build before it
# runs anything: exit 2 with the argument named.
set(study ${PROJECT_SOURCE_DIR}/cases/speed-accuracy-study/study.sh)
set(study_case ${PROJECT_SOURCE_DIR}/cases/speed-accuracy-study)
add_test(NAME "verify-cli: study-unknown-argument"
         COMMAND ${CMAKE_COMMAND} -DEXE=sh "-DARGS=${study}|$<TARGET_FILE:wetdem>|${study_case}|${cli_out}/study-bad|sizes=10|tolerance=1e-2"
                 -DRC=2 "-DERR=unknown argument 'tolerance=1e-2'" -P ${PROJECT_SOURCE_DIR}/tests/cli/check_command.cmake)
add_test(NAME "verify-cli: study-reference-not-a-law"
         COMMAND ${CMAKE_COMMAND} -DEXE=sh "-DARGS=${study}|$<TARGET_FILE:wetdem>|${study_case}|${cli_out}/study-bad|sizes=10|laws=table toroidal|reference=young-laplace"
                 -DRC=2 "-DERR=reference law 'young-laplace' is not in laws='table toroidal'" -P ${PROJECT_SOURCE_DIR}/tests/cli/check_command.cmake)
add_test(NAME "verify-cli: study-reference-fixed-only"
         COMMAND ${CMAKE_COMMAND} -DEXE=sh "-DARGS=${study}|$<TARGET_FILE:wetdem>|${study_case}|${cli_out}/study-bad|sizes=10|laws=table|reference=table|tolerances.table=none"
                 -DRC=2 "-DERR=reference law 'table' has no relaxed tolerance" -P ${PROJECT_SOURCE_DIR}/tests/cli/check_command.cmake)
set_tests_properties("verify-cli: study-unknown-argument" "verify-cli: study-reference-not-a-law"
                     "verify-cli: study-reference-fixed-only" PROPERTIES LABELS unit)
