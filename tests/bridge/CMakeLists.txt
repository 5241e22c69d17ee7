wetdem_add_catch_test(test_bridge LABELS unit
  SOURCES test_toroidal.cpp test_young_laplace.cpp test_table.cpp test_regression.cpp test_extremes.cpp test_yade_tables.cpp test_properties.cpp test_fast_math.cpp test_table_batch.cpp test_table_memo.cpp
  LIBS GSL::gsl OpenMP::OpenMP_CXX hdf5::hdf5)

# CLI contract of `wetdem bridge` and `wetdem bridge-table` (exit codes, JSON keys, messages naming the option).

wetdem_cli_test(bridge-json RC 0
  OUT "\"law\": \"young-laplace\",.*\"exists\": true,.*\"volume\": [0-9.e-]+,.*\"force\": [0-9.e-]+,.*\"filling_angle_1\": .*\"filling_angle_2\": .*\"neck_radius\": .*\"rupture_gap\": [0-9.e-]+"
  ARGS bridge --r1 1e-4 --r2 2e-4 --gap 1e-6 --suction 1000 --json)
wetdem_cli_test(bridge-toroidal RC 0 OUT "\"law\": \"toroidal\""
  ARGS bridge --r1 1e-4 --r2 1e-4 --gap 0 --suction 1000 --law toroidal --json)
wetdem_cli_test(bridge-past-rupture RC 0 OUT "\"exists\": false,.*\"volume\": 0\\.0,.*\"force\": 0\\.0"
  ARGS bridge --r1 1e-4 --r2 1e-4 --gap 1e-4 --suction 1000 --json)
wetdem_cli_test(bridge-unknown-law RC 2 ERR "circle.*young-laplace.*mikami"
  ARGS bridge --r1 1e-4 --r2 1e-4 --gap 0 --suction 1000 --law circle)
wetdem_cli_test(bridge-negative-gap RC 2 ERR "gap"
  ARGS bridge --r1 1e-4 --r2 1e-4 --gap -1e-6 --suction 1000)
wetdem_cli_test(bridge-contact-angle RC 2 ERR "contact angle.*pi/2"
  ARGS bridge --r1 1e-4 --r2 1e-4 --gap 0 --suction 1000 --contact-angle 1.6)
wetdem_cli_test(bridge-missing-r2 RC 2 ERR "--r2" ARGS bridge --r1 1e-4 --gap 0 --suction 1000)
wetdem_cli_test(bridge-table-missing-file RC 2 ERR "nothere.h5"
  ARGS bridge --r1 1e-4 --r2 1e-4 --gap 0 --suction 1000 --law table --table nothere.h5)
wetdem_cli_test(bridge-table-bad-grid RC 2 ERR "gap_nodes"
  ARGS bridge-table --out bad.h5 --gap-nodes 2)
# A grid beyond the generator's range: the error thrown inside the OpenMP loop reaches the user (exit 2),
# not std::terminate (exit 134).
wetdem_cli_test(bridge-table-ratio-beyond-range RC 2 ERR "no bridge family"
  ARGS bridge-table --out bad.h5 --ratio-max 1e200)
