# Studies on a cluster scheduler (docs/cluster.md).
#   slurm: one-node Slurm  tests/slurm/slurm_verify.sh starts munged, slurmctld and slurmd on localhost, runs
#                          `wetdem verify --scheduler slurm` and an ensemble as job arrays, compares them with local
#                          runs, stops the daemons; skipped (77) with the reason without slurm-wlm/munge or root.
#   slurm-cli, test_slurm  the option checks and the generated task list and script (need no Slurm).
add_test(NAME "slurm: verify and an ensemble as job arrays on a one-node Slurm equal local runs"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_verify.sh $<TARGET_FILE:wetdem> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/one-node)
# RUN_SERIAL: the daemons and the tasks want the 2 CPUs the node declares.
set_tests_properties("slurm: verify and an ensemble as job arrays on a one-node Slurm equal local runs"
  PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 600)

set(out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
wetdem_cli_test(time-format PREFIX slurm-cli RC 2 ERR "--slurm-time '1:2:3:4': give a positive time as Slurm reads it"
  ARGS verify --out ${out} --case closedform-lattice-swcc --scheduler slurm --slurm-time 1:2:3:4)
wetdem_cli_test(zero-time PREFIX slurm-cli RC 2 ERR "--slurm-time '0:00'"
  ARGS verify --out ${out} --case closedform-lattice-swcc --scheduler slurm --slurm-time 0:00)
wetdem_cli_test(account-name PREFIX slurm-cli RC 2 ERR "--slurm-account 'my project': a Slurm name is letters"
  ARGS verify --out ${out} --case closedform-lattice-swcc --scheduler slurm "--slurm-account=my project")
wetdem_cli_test(without-slurm PREFIX slurm-cli RC 2 ERR "--slurm-partition applies to --scheduler slurm only"
  ARGS verify --out ${out} --case closedform-lattice-swcc --slurm-partition short)
wetdem_cli_test(own-option PREFIX slurm-cli RC 2 ERR "--slurm-option '--array=0-3': wetdem sets --array itself"
  ARGS verify --out ${out} --case closedform-lattice-swcc --scheduler slurm --slurm-option=--array=0-3)
wetdem_cli_test(bad-option PREFIX slurm-cli RC 2 ERR "--slurm-option 'qos normal': give one sbatch option"
  ARGS verify --out ${out} --case closedform-lattice-swcc --scheduler slurm "--slurm-option=qos normal")
wetdem_cli_test(jobs PREFIX slurm-cli RC 2 ERR "--jobs is for local runs"
  ARGS verify --out ${out} --case closedform-lattice-swcc --scheduler slurm --jobs 2)
wetdem_cli_test(step PREFIX slurm-cli RC 2 ERR "give --step all \\(the default\\) or report, not --step run"
  ARGS verify --out ${out} --case closedform-lattice-swcc --scheduler slurm --step run)
wetdem_cli_test(member-needs-ensemble PREFIX slurm-cli RC 2 ERR "--member needs --ensemble"
  ARGS reference update --case closedform-lattice-swcc --member 3)

wetdem_add_catch_test(test_slurm LABELS unit SOURCES test_slurm.cpp LIBS wetdem_verification)
