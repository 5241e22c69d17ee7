# CLI contract: exit codes (0 success, 1 failed check, 2 bad input) and messages that name the option.
# (wetdem_cli_test is defined in tests/CMakeLists.txt)

wetdem_cli_test(help RC 0 OUT "closed-form" ARGS --help)
wetdem_cli_test(no-subcommand RC 2 ERR "subcommand" ARGS)
wetdem_cli_test(closed-form-help RC 0 OUT "--packing" ARGS closed-form --help)
wetdem_cli_test(closed-form-json RC 0
  OUT "\"critical_filling_angle\": 0.785398163397448[0-9]*,.*\"fused\": false,.*\"saturation\": 0\\.[0-9]+"
  ARGS closed-form --packing cubic --diameter 2e-4 --suction 1000 --json)
wetdem_cli_test(closed-form-flooded RC 0 OUT "\"fused\": true.*\"saturation\": 1\\.0"
  ARGS closed-form --packing tetrahedral --diameter 2e-4 --suction 100 --json)
wetdem_cli_test(closed-form-zero-suction RC 0 OUT "\"suction_stress\": 0\\.0"
  ARGS closed-form --packing cubic --diameter 2e-4 --suction 0 --json)
wetdem_cli_test(closed-form-unknown-packing RC 2 ERR "--packing.*hexagonal"
  ARGS closed-form --packing hexagonal --diameter 2e-4 --suction 10 --json)
wetdem_cli_test(closed-form-negative-diameter RC 2 ERR "diameter = -0\\.001.*> 0"
  ARGS closed-form --packing cubic --diameter -1e-3 --suction 10 --json)
wetdem_cli_test(closed-form-zero-surface-tension RC 2 ERR "surface tension = 0"
  ARGS closed-form --packing cubic --diameter 1e-3 --suction 10 --surface-tension 0 --json)
wetdem_cli_test(closed-form-negative-suction RC 2 ERR "suction = -5"
  ARGS closed-form --packing cubic --diameter 1e-3 --suction -5 --json)
wetdem_cli_test(closed-form-nan-suction RC 2 ERR "suction"
  ARGS closed-form --packing cubic --diameter 1e-3 --suction nan --json)
wetdem_cli_test(closed-form-missing-suction RC 2 ERR "--suction"
  ARGS closed-form --packing cubic --diameter 1e-3 --json)
wetdem_cli_test(permeability RC 0 OUT "\"saturated_hydraulic_conductivity_m_per_s\": [0-9.e-]+"
  ARGS permeability ${PROJECT_SOURCE_DIR}/reference/golden/psd-study-small/psd1-n500.csv
       --scene ${PROJECT_SOURCE_DIR}/cases/psd-study-small/psd1-n500.toml --json)
wetdem_cli_test(permeability-no-porosity RC 2 ERR "porosity"
  ARGS permeability ${PROJECT_SOURCE_DIR}/reference/data/toyoura-sand-swrc.csv
       --scene ${PROJECT_SOURCE_DIR}/cases/psd-study-small/psd1-n500.toml --json)

# OpenMP wait policy: PASSIVE unless the user set one (cli/openmp_wait_policy.hpp), as the runtime reports it.
add_test(NAME "cli: OpenMP wait policy passive unless set"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/openmp_wait_policy.sh cli $<TARGET_FILE:wetdem>
          ${PROJECT_SOURCE_DIR}/examples/lattice-simple-cubic.toml ${CMAKE_CURRENT_BINARY_DIR}/openmp_wait_policy)
set_tests_properties("cli: OpenMP wait policy passive unless set" PROPERTIES LABELS unit)
