cmake_minimum_required(VERSION 3.25)
project(rsph VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RSPH_BUILD_TESTS "Build the doctest suite" ON)
option(RSPH_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)

# Sanitizer builds (tests/sanitizers.sh): -DRSPH_SANITIZE=address,undefined or thread instruments
# every target of the project, compile and link. A TSan build leaves out the AVX2 clones: their
# ifunc resolvers run while the loader relocates, before the TSan runtime is up, and the binary
# segfaults before main.
set(RSPH_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread (empty: none)")
if(RSPH_SANITIZE)
  add_compile_options(-fsanitize=${RSPH_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RSPH_SANITIZE})
  if(RSPH_SANITIZE MATCHES "thread")
    set(RSPH_CLONES OFF CACHE BOOL "Carry the AVX2 clones of the hot loops (OFF: the portable SSE2 code only)" FORCE)
  endif()
endif()
# libFuzzer targets (tests/fuzz/, clang only): every target gets the coverage instrumentation.
option(RSPH_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(RSPH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Every dependency is a Debian package (see tests/setup.sh); nothing is downloaded.
find_package(TBB REQUIRED COMPONENTS tbb)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
# Parallel HDF5 (Debian's libhdf5-openmpi-dev): the ranks of a distributed run write each snapshot
# together, and the same library serves a run without mpirun. A build folder configured against
# the serial library before is pointed at the parallel one.
set(HDF5_PREFER_PARALLEL TRUE)
if(HDF5_C_COMPILER_EXECUTABLE MATCHES "h5cc$")
  get_cmake_property(cached CACHE_VARIABLES)
  foreach(v IN LISTS cached)
    if(v MATCHES "^HDF5_")
      unset(${v} CACHE)
    endif()
  endforeach()
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "rsph needs the parallel HDF5 library (Debian: libhdf5-openmpi-dev); found ${HDF5_C_LIBRARIES}")
endif()
# Distributed runs (mpirun -n N rsph run ...); a run started without mpirun never calls MPI.
find_package(MPI REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Warnings for the project's own code only; third-party headers are included as SYSTEM.
add_library(rsph_warnings INTERFACE)
target_compile_options(rsph_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(engine)

# cmake --install build --prefix P: P/bin/rsph and rsph-paraview, the Python helpers (rsph_yt,
# rsph_paraview) in P/${RSPH_PYTHON_DIR}, the case files and their scripts in P/share/rsph/cases.
# Debian's python3 reads lib/python3/dist-packages under /usr only: under any other prefix set
# PYTHONPATH=P/lib/python3/dist-packages.
set(RSPH_PYTHON_DIR lib/python3/dist-packages CACHE STRING "Where the Python helpers go, under the prefix")
install(TARGETS rsph RUNTIME DESTINATION bin)
install(PROGRAMS python/rsph_paraview.py DESTINATION bin RENAME rsph-paraview)
install(FILES python/rsph_yt.py python/rsph_paraview.py DESTINATION ${RSPH_PYTHON_DIR})
install(DIRECTORY cases/ DESTINATION share/rsph/cases USE_SOURCE_PERMISSIONS
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.py" PATTERN "*.sh"
        PATTERN "figures" EXCLUDE PATTERN "results" EXCLUDE PATTERN "__pycache__" EXCLUDE)

if(RSPH_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  add_subdirectory(tests)
endif()

if(RSPH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
