target_sources(wetdem_model PRIVATE fusion.cpp fusion_regularised.cpp air_redistribution.cpp bridge_network.cpp network_builder.cpp water_state.cpp suction_test.cpp capillary_forces.cpp)
