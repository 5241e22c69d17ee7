wetdem_add_catch_test(test_dem LABELS unit
  SOURCES test_lattice_packing.cpp test_neighbours.cpp test_stress.cpp test_contact.cpp test_psd.cpp test_preparation.cpp test_threads.cpp test_sample_preparation.cpp test_walls.cpp test_density_scaling.cpp test_kinetic_measure.cpp test_lean_steps.cpp test_spatial_order.cpp test_contact_candidates.cpp test_full_steps.cpp test_thread_layout.cpp test_team_barrier.cpp test_team_balance.cpp test_leapfrog.cpp test_partner_core_watch.cpp
  LIBS OpenMP::OpenMP_CXX)
