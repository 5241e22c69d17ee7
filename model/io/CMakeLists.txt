target_sources(wetdem_model PRIVATE atomic_file.cpp hdf5_writer.cpp suction_curve.cpp csv_table.cpp vtkhdf.cpp
  hdf5_reader.cpp snapshot.cpp curve_diff.cpp packing_import.cpp memory_budget.cpp toml_table_reader.cpp)
# toml_table_reader.cpp: the TOML reader of scene and case files; toml++ is the model's private dependency.
