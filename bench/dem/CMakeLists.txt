add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE wetdem::model benchmark::benchmark OpenMP::OpenMP_CXX wetdem_warnings)
target_include_directories(bench_dem PRIVATE ${PROJECT_SOURCE_DIR}/bench)
