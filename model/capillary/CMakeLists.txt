target_sources(wetdem_model PRIVATE fusion.cpp fusion_regularised.cpp air_redistribution.cpp bridge_network.cpp network_builder.cpp network_builder_kernels.cpp water_state.cpp suction_test.cpp capillary_forces.cpp)
# fusion.cpp calls fusion_test_angle (the one definition, exported) in its pair loops: without semantic
# interposition GCC may inline it there instead of calling it through the PLT for every bridge end.
# -ffp-contract=off: its vector clones (one with FMA) compute each cap test with the operations of the scalar
# code, in its order (fusion.cpp).
set_source_files_properties(fusion.cpp TARGET_DIRECTORY wetdem_model PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>;-ffp-contract=off")
# network_builder_kernels.cpp: the builder's vector loops over a block (clones with AVX-512 / AVX2); the
# scalar code's operations in its order in every lane: no contraction into FMA, square roots without errno,
# selects that may compute both arms (no flag changes a result); -Wno-psabi as table_kernels.cpp.
set_source_files_properties(network_builder_kernels.cpp TARGET_DIRECTORY wetdem_model PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math;-Wno-psabi")
