# Finds every third-party dependency, failing early with the Debian package that provides it.
# scripts/install-deps.sh installs all of them (make deps).

function(haff_missing what debian_package)
  message(FATAL_ERROR
    "haff: ${what} not found.\n"
    "  Install it with:   sudo apt-get install ${debian_package}\n"
    "  or install everything haff needs with:   make deps   (scripts/install-deps.sh)")
endfunction()

find_package(Threads REQUIRED)

find_package(GSL QUIET)
if(NOT TARGET GSL::gsl)
  haff_missing("GSL (GNU Scientific Library)" libgsl-dev)
endif()

find_package(SUNDIALS QUIET COMPONENTS cvode)
if(NOT TARGET SUNDIALS::cvode)
  haff_missing("SUNDIALS CVODE" libsundials-dev)
endif()

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  haff_missing("Eigen3" libeigen3-dev)
endif()

# The serial HDF5 build. Debian's plain hdf5 pkg-config entry may point to the MPI build once
# MPI packages are installed, so FindHDF5 is told not to prefer the parallel library.
set(HDF5_PREFER_PARALLEL FALSE)
find_package(HDF5 QUIET COMPONENTS C)
if(NOT HDF5_FOUND)
  haff_missing("HDF5 (serial C library)" libhdf5-dev)
endif()
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "haff: FindHDF5 found a parallel HDF5 build (${HDF5_C_LIBRARIES}); haff needs the serial one "
                      "(libhdf5-dev). Set HDF5_C_COMPILER_EXECUTABLE=/usr/bin/h5cc.")
endif()
if(NOT TARGET hdf5::hdf5)
  add_library(hdf5::hdf5 INTERFACE IMPORTED)
  target_include_directories(hdf5::hdf5 INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(hdf5::hdf5 INTERFACE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
  target_compile_definitions(hdf5::hdf5 INTERFACE ${HDF5_DEFINITIONS})
endif()

find_package(GTest QUIET)
if(NOT TARGET GTest::gtest_main)
  haff_missing("GoogleTest" libgtest-dev)
endif()

find_package(benchmark QUIET)
if(NOT TARGET benchmark::benchmark)
  haff_missing("Google Benchmark" libbenchmark-dev)
endif()

find_package(CLI11 QUIET CONFIG)
if(NOT TARGET CLI11::CLI11)
  haff_missing("CLI11" libcli11-dev)
endif()

find_package(tomlplusplus QUIET)
if(NOT TARGET tomlplusplus::tomlplusplus)
  haff_missing("toml++" libtomlplusplus-dev)
endif()

find_package(nlohmann_json 3 QUIET)
if(NOT TARGET nlohmann_json::nlohmann_json)
  haff_missing("nlohmann-json" nlohmann-json3-dev)
endif()

find_package(fmt QUIET)
if(NOT TARGET fmt::fmt)
  haff_missing("fmt" libfmt-dev)
endif()

find_package(spdlog QUIET)
if(NOT TARGET spdlog::spdlog)
  haff_missing("spdlog" libspdlog-dev)
endif()

find_path(RANDOM123_INCLUDE_DIR Random123/philox.h)
if(NOT RANDOM123_INCLUDE_DIR)
  haff_missing("Random123 (counter-based random numbers)" librandom123-dev)
endif()
add_library(haff_random123 INTERFACE)
add_library(Random123::Random123 ALIAS haff_random123)
target_include_directories(haff_random123 SYSTEM INTERFACE ${RANDOM123_INCLUDE_DIR})

# FFTW: the mesh FFTs of the real-space velocity correlation (md/observers/mesh_correlation.cpp).
find_path(FFTW3_INCLUDE_DIR fftw3.h)
find_library(FFTW3_LIBRARY fftw3)
if(NOT FFTW3_INCLUDE_DIR OR NOT FFTW3_LIBRARY)
  haff_missing("FFTW 3" libfftw3-dev)
endif()
add_library(haff_fftw3 INTERFACE)
add_library(FFTW3::fftw3 ALIAS haff_fftw3)
target_include_directories(haff_fftw3 SYSTEM INTERFACE ${FFTW3_INCLUDE_DIR})
target_link_libraries(haff_fftw3 INTERFACE ${FFTW3_LIBRARY})

# MPI is optional: the ensemble runner spreads realisations over ranks when it is built in.
set(HAFF_HAVE_MPI OFF)
if(NOT HAFF_MPI STREQUAL "OFF")
  find_package(MPI QUIET COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(HAFF_HAVE_MPI ON)
  elseif(HAFF_MPI STREQUAL "ON")
    haff_missing("MPI (OpenMPI)" "libopenmpi-dev openmpi-bin")
  endif()
endif()
message(STATUS "haff: MPI ensemble runner: ${HAFF_HAVE_MPI}")

# Plots and h5py-based tests use Debian's interpreter, which carries matplotlib and h5py.
set(HAFF_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with matplotlib, numpy and h5py")
