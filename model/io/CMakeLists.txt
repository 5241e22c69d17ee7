target_sources(wetdem_model PRIVATE atomic_file.cpp hdf5_writer.cpp suction_curve.cpp csv_table.cpp vtkhdf.cpp
  hdf5_reader.cpp snapshot.cpp curve_diff.cpp packing_import.cpp)
