# The engine: header-only physics (core, kernels, riemann, schemes, stages, graph) plus a small
# compiled library for I/O and case set-up, and the `rsph` command line.
add_library(rsph_engine STATIC
  io/params.cpp
  io/snapshot.cpp
  io/initial_conditions.cpp
  io/xdmf.cpp
  io/run_output.cpp
  io/checkpoint.cpp
  io/xxhash64.cpp
  io/atomic_file.cpp
  io/folder_lock.cpp
  io/build_id.cpp
  io/limits.cpp
  distributed/comm.cpp
  distributed/snapshot_share.cpp
  cases/scheme_keys.cpp
  cases/shock_tube.cpp
  cases/shock_tube_case.cpp
  cases/shock_tube_run.cpp
  cases/free_jet.cpp
  cases/free_jet_case.cpp
  cases/free_jet_run.cpp
  cases/initial_conditions_case.cpp
  cases/registry.cpp
  cases/kelvin_helmholtz_case.cpp
  cases/gresho_case.cpp
  cases/linear_wave_case.cpp
  cases/noh_case.cpp
  cases/sedov_case.cpp
)
# The step's stages once per dimension and kernel (graph/step_context.hpp), each its own
# translation unit so that they compile in parallel; the list is kernels/kernel_table.hpp's.
foreach(RSPH_KERNEL GaussianKernel CubicSplineKernel WendlandC2Kernel WendlandC4Kernel)
  foreach(RSPH_DIM 1 2 3)
    set(instance ${CMAKE_CURRENT_BINARY_DIR}/step_instances/${RSPH_KERNEL}_${RSPH_DIM}d.cpp)
    configure_file(graph/step_instance.cpp.in ${instance} @ONLY)
    target_sources(rsph_engine PRIVATE ${instance})
  endforeach()
endforeach()
target_include_directories(rsph_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(rsph_engine SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(rsph_engine
  PUBLIC TBB::tbb Eigen3::Eigen nanoflann::nanoflann nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES} MPI::MPI_C
  PRIVATE yaml-cpp rsph_warnings)
# hdf5.h (the parallel build) includes mpi.h: its C interface only, not OpenMPI's deprecated C++ one.
target_compile_definitions(rsph_engine PUBLIC EIGEN_NO_DEBUG OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
# No fused multiply-add contraction: the pair symmetry tests are bitwise, and results must not
# change with -march. No errno from sqrt and no FP traps: neither changes a value, and without
# them the compiler keeps a branch around every sqrt and every select of a computed value, which
# stops the pair loops from vectorising (stages/pair_batch.hpp).
target_compile_options(rsph_engine PUBLIC -ffp-contract=off -fno-math-errno -fno-trapping-math)
# The default build runs on any x86-64; its hot loops carry AVX2 clones picked at load time
# (core/vector_clones.hpp). RSPH_NATIVE compiles everything for the build machine instead.
# Results stay bitwise the same: no contraction, and every vectorised operation is correctly rounded.
option(RSPH_NATIVE "Tune the build for this machine (-march=native)" OFF)
if(RSPH_NATIVE)
  target_compile_options(rsph_engine PUBLIC -march=native)
  target_compile_definitions(rsph_engine PUBLIC RSPH_NATIVE_BUILD)
endif()
option(RSPH_CLONES "Carry the AVX2 clones of the hot loops (OFF: the portable SSE2 code only)" ON)
if(NOT RSPH_CLONES)
  target_compile_definitions(rsph_engine PUBLIC RSPH_NO_CLONES)
endif()

add_executable(rsph app/main.cpp app/bench_command.cpp app/operator_new.cpp)
target_link_libraries(rsph PRIVATE rsph_engine CLI11::CLI11 rsph_warnings)
target_compile_definitions(rsph PRIVATE RSPH_VERSION="${PROJECT_VERSION}")
set_target_properties(rsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
