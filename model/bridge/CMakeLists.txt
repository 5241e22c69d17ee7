# Liquid bridge laws (issue 3): law.hpp is the interface, registry.cpp holds one row per law
# (bridge/registry.hpp) and builds a law by name. The table law is four files with one job each: the checks
# and entry points (table.cpp), the interpolation kernels (table_kernels.cpp), the per-thread slice cache
# (table_cache.cpp) and the generation (table_generate.cpp); its HDF5 file is table_hdf5.cpp.
target_sources(wetdem_model PRIVATE accuracy.cpp dimensionless.cpp regression.cpp registry.cpp table.cpp table_cache.cpp table_hdf5.cpp toroidal.cpp yade_tables.cpp young_laplace.cpp)

# The table's arithmetic: the kernels promise bitwise equal results on the slice, direct and memo paths and
# from evaluate_many, and the generation a table independent of the build. Compiled as one object library
# with -ffp-contract=off: no contraction of a * b + c into FMA, which a build for another -march (or another
# compiler's default: Clang contracts within an expression) could apply differently to each path.
add_library(wetdem_bridge_kernels OBJECT table_kernels.cpp table_generate.cpp)
set_target_properties(wetdem_bridge_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(wetdem_bridge_kernels PRIVATE -ffp-contract=off)
# The batched memo lookup's square roots in vector lanes: without errno (a square root of a negative number
# never reaches them), the same correctly rounded result; its selects may compute both arms
# (-fno-trapping-math: no flag changes a result). -Wno-psabi: GCC's note on passing 4-wide vectors (its helpers
# are always inlined: no call passes one), which the pragma in the file does not silence.
set_source_files_properties(table_kernels.cpp TARGET_DIRECTORY wetdem_bridge_kernels PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-Wno-psabi")
target_include_directories(wetdem_bridge_kernels PRIVATE $<TARGET_PROPERTY:wetdem_model,INCLUDE_DIRECTORIES>)
target_link_libraries(wetdem_bridge_kernels PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX wetdem_warnings)
target_compile_features(wetdem_bridge_kernels PRIVATE cxx_std_20)
target_sources(wetdem_model PRIVATE $<TARGET_OBJECTS:wetdem_bridge_kernels>)
