# Every dependency is a Debian package; scripts/install-deps.sh installs them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

# HDF5's module gives variables; wrap them in one target.
add_library(bedshear_hdf5 INTERFACE)
target_include_directories(bedshear_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(bedshear_hdf5 INTERFACE ${HDF5_LIBRARIES})
target_compile_definitions(bedshear_hdf5 INTERFACE ${HDF5_DEFINITIONS})
