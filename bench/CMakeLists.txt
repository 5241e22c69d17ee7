# Google Benchmark programs (speed is measured here, never in timed tests). See README "Benchmarks".
find_package(benchmark REQUIRED)
add_executable(bench_closedform bench_closedform.cpp)
target_link_libraries(bench_closedform PRIVATE wetdem::model benchmark::benchmark wetdem_warnings)

# Further benchmark programs: each bench/<topic>/CMakeLists.txt adds its own.
foreach(topic bridge dem capillary yade lammps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${topic}/CMakeLists.txt)
    add_subdirectory(${topic})
  endif()
endforeach()
