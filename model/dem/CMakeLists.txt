target_sources(wetdem_model PRIVATE
  particles.cpp cell.cpp packing_lattice.cpp neighbours.cpp stress.cpp
  contact_law.cpp pair_list.cpp servo.cpp simulation.cpp psd.cpp packing_random.cpp preparation.cpp
  sample_preparation.cpp walls.cpp relax_progress.cpp packing_numbering.cpp spatial_order.cpp)
