wetdem_add_catch_test(test_closedform LABELS unit
  SOURCES test_lattice.cpp test_extremes.cpp test_properties.cpp
  LIBS GSL::gsl Boost::headers)
