# Liquid bridge laws (issue 3): law.hpp is the interface, registry.cpp holds one row per law
# (bridge/registry.hpp) and builds a law by name.
target_sources(wetdem_model PRIVATE accuracy.cpp dimensionless.cpp regression.cpp registry.cpp table.cpp table_generate.cpp table_hdf5.cpp toroidal.cpp yade_tables.cpp young_laplace.cpp)
# The table law promises bitwise equal results on its slice and direct paths and from evaluate_many: no
# contraction of a * b + c into FMA, which a build for another -march could apply differently to each path.
set_source_files_properties(table.cpp table_generate.cpp TARGET_DIRECTORY wetdem_model PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
