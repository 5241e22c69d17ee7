# The wetdem/Yade benchmarks (bench/yade/run.sh; README "Performance") and the packings and DEM side of the
# wetdem/LAMMPS benchmark (bench/lammps/run.sh). Not ctest tests.
add_library(wetdem_yade_bench STATIC packing_text.cpp detection_range.cpp)
target_include_directories(wetdem_yade_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(wetdem_yade_bench PUBLIC wetdem::model PRIVATE wetdem_warnings)

add_executable(yade_prep yade_prep.cpp)
target_link_libraries(yade_prep PRIVATE wetdem_yade_bench CLI11::CLI11 wetdem_warnings)

add_executable(bench_yade_capillary bench_yade_capillary.cpp)
target_link_libraries(bench_yade_capillary PRIVATE wetdem_yade_bench benchmark::benchmark CLI11::CLI11
                      OpenMP::OpenMP_CXX wetdem_warnings)

add_executable(bench_dem_packing bench_dem_packing.cpp)
target_link_libraries(bench_dem_packing PRIVATE wetdem_yade_bench CLI11::CLI11 OpenMP::OpenMP_CXX wetdem_warnings)
