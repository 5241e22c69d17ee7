# The wetdem/LAMMPS benchmark (bench/lammps/run.sh; README "Performance"). Not a ctest test.
add_executable(lammps_data lammps_data.cpp)
target_link_libraries(lammps_data PRIVATE wetdem_yade_bench CLI11::CLI11 wetdem_warnings)
