target_sources(wetdem_model PRIVATE fusion.cpp fusion_regularised.cpp air_redistribution.cpp bridge_network.cpp network_builder.cpp water_state.cpp suction_test.cpp capillary_forces.cpp)
# fusion.cpp calls fusion_test_angle (the one definition, exported) in its pair loops: without semantic
# interposition GCC may inline it there instead of calling it through the PLT for every bridge end.
# -ffp-contract=off: its vector clones (one with FMA) compute each cap test with the operations of the scalar
# code, in its order (fusion.cpp).
set_source_files_properties(fusion.cpp TARGET_DIRECTORY wetdem_model PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>;-ffp-contract=off")
