# The wetdem model library: everything physical lives here, one folder per component.
#   core/        errors, units, version: what every component shares
#   closedform/  Wang & Li (2015) section 3.1, the lattice closed forms (eqs. 7-15)
#   bridge/      liquid bridge laws: exact Young-Laplace, table, toroidal, regression laws
#   dem/         particles, contacts, periodic cell, neighbour search, integration, packings
#   scene/       TOML scene files: parsing and validation
#   capillary/   bridges on a packing, fusion, the suction-controlled test
#   hydraulics/  SWCC fits (VG, BC, FX), Mualem/Burdine, Kozeny-Carman
#   io/          HDF5, CSV, VTK output
# Components add their sources with target_sources() in their own CMakeLists.txt.
add_library(wetdem_model SHARED)
add_library(wetdem::model ALIAS wetdem_model)
# SOVERSION major.minor: before 1.0 a minor release may change the ABI (the package's SameMinorVersion).
set_target_properties(wetdem_model PROPERTIES OUTPUT_NAME wetdem EXPORT_NAME model VERSION ${PROJECT_VERSION}
                                              SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# Installed, the headers live under include/wetdem/<component>/ and a consumer writes
# #include <wetdem/closedform/lattice_state.hpp>; include/wetdem is on the path too because the headers
# include each other by component ("core/errors.hpp"), as in the source tree.
target_include_directories(wetdem_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/wetdem>)
target_link_libraries(wetdem_model
  PUBLIC Eigen3::Eigen
  PRIVATE GSL::gsl OpenMP::OpenMP_CXX hdf5::hdf5 $<BUILD_INTERFACE:wetdem_warnings> $<BUILD_INTERFACE:PkgConfig::TOMLPP>)
target_compile_features(wetdem_model PUBLIC cxx_std_20)

configure_file(core/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.hpp @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wetdem/core)

# Each component folder with a CMakeLists.txt adds its sources (the order is only for readability).
foreach(component core closedform bridge dem scene capillary hydraulics io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
