# Every dependency comes from a Debian 12 package (ci/install-deps.sh lists them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)            # libeigen3-dev
find_package(GSL 2.7 REQUIRED)                         # libgsl-dev
find_package(HDF5 REQUIRED COMPONENTS C)               # libhdf5-dev
find_package(OpenMP REQUIRED COMPONENTS CXX)           # gcc's libgomp
find_package(nlohmann_json 3.11 REQUIRED)              # nlohmann-json3-dev (JSON output)
find_package(CLI11 REQUIRED)                           # libcli11-dev (the wetdem command line)
find_package(Boost 1.74 REQUIRED)                      # libboost-dev (header-only: quad-precision test references)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus>=3.3)  # libtomlplusplus-dev (scene files)
