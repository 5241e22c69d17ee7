target_sources(wetdem_model PRIVATE keys.cpp section_reader.cpp parse.cpp restart_file.cpp scene_runner.cpp size_distribution.cpp
  packing_file.cpp progress.cpp)
