foreach(name bench_capillary bench_relaxed_step bench_spatial_order bench_fusion_count)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  target_link_libraries(${name} PRIVATE wetdem::model benchmark::benchmark OpenMP::OpenMP_CXX wetdem_warnings)
endforeach()
# The relaxed-step benchmark keeps its prepared packings in the packing text format of bench/yade.
target_link_libraries(bench_relaxed_step PRIVATE wetdem_yade_bench)
# The fusion-count benchmark reads a packing text file (WETDEM_FUSION_PACKING).
target_link_libraries(bench_fusion_count PRIVATE wetdem_yade_bench)
# Resident memory per particle, candidate and bridge (plain program, no Google Benchmark: it measures bytes).
add_executable(bench_memory bench_memory.cpp)
target_link_libraries(bench_memory PRIVATE wetdem::model wetdem_warnings OpenMP::OpenMP_CXX)
