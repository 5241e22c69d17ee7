target_sources(wetdem_model PRIVATE
  particles.cpp cell.cpp packing_lattice.cpp neighbours.cpp stress.cpp
  contact_law.cpp pair_list.cpp servo.cpp simulation.cpp psd.cpp packing_random.cpp preparation.cpp
  sample_preparation.cpp walls.cpp relax_progress.cpp packing_numbering.cpp spatial_order.cpp
  thread_layout.cpp team_barrier.cpp team_balance.cpp contact_candidates.cpp partner_core_watch.cpp)

# The contact-force pair kernel (pair_kernel.cpp) promises each pair the bits of the scalar contact law on any
# CPU: one object library with -ffp-contract=off (no a * b + c contracted into FMA, which Clang's default or
# another -march could apply) and -fno-math-errno (sqrt without the errno check, so the lanes vectorise; the
# root is the same correctly rounded value) and -fno-trapping-math (the selects of a lane may compute both arms;
# no flag changes a result: no reassociation, no contraction).
add_library(wetdem_dem_kernels OBJECT pair_kernel.cpp leapfrog.cpp)
set_target_properties(wetdem_dem_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(wetdem_dem_kernels PRIVATE -ffp-contract=off -fno-math-errno -fno-trapping-math)
target_include_directories(wetdem_dem_kernels PRIVATE $<TARGET_PROPERTY:wetdem_model,INCLUDE_DIRECTORIES>)
target_link_libraries(wetdem_dem_kernels PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX wetdem_warnings)
target_compile_features(wetdem_dem_kernels PRIVATE cxx_std_20)
target_sources(wetdem_model PRIVATE $<TARGET_OBJECTS:wetdem_dem_kernels>)
