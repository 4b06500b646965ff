# nlcwfs: reconstructor of a nonlinear curvature wavefront sensor.
# Layers (dependencies one way): fixedpoint -> hls -> testbench; model stands
# alone; apps, bench and tests use them.
cmake_minimum_required(VERSION 3.22)
project(nlcwfs VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NLCWFS_AP_TYPES "Build the kernels against the vendor's ap_fixed.h" OFF)
set(AP_TYPES_INCLUDE_DIR "" CACHE PATH "Folder holding the vendor's ap_fixed.h")
option(NLCWFS_BUILD_BENCH "Build the benchmarks in bench/" ON)
# mpirun -np K nlcwfs study ... splits a study's points over K ranks
# (docs/usage.md, "Studies on a cluster"); without it nothing links MPI.
option(NLCWFS_MPI "Build nlcwfs study for mpirun (Debian's OpenMPI)" OFF)

# Warnings are errors on project code only; no -ffast-math anywhere in model/
# or fixedpoint/ (results must be reproducible bit for bit).
add_library(nlcwfs_warnings INTERFACE)
target_compile_options(nlcwfs_warnings INTERFACE -Wall -Wextra -Werror)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CFITSIO REQUIRED IMPORTED_TARGET cfitsio)
pkg_check_modules(FFTW3 IMPORTED_TARGET fftw3)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_path(KISSFFT_INCLUDE_DIR kissfft.hh PATH_SUFFIXES kissfft REQUIRED)
if(NLCWFS_MPI)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND OR NOT MPIEXEC_EXECUTABLE)
    message(FATAL_ERROR "NLCWFS_MPI=ON but no MPI C++ library and mpirun were found; allowed: install them "
                        "(libopenmpi-dev openmpi-bin, scripts/install-deps.sh) or configure with -DNLCWFS_MPI=OFF")
  endif()
endif()

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(model)
add_subdirectory(fixedpoint)
add_subdirectory(hls)
add_subdirectory(testbench)
add_subdirectory(apps)
add_subdirectory(python)  # after apps: it links the command's library
add_subdirectory(tests)
if(NLCWFS_BUILD_BENCH)
  find_package(benchmark QUIET)
  add_subdirectory(bench)
endif()
