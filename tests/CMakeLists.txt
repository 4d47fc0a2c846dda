# doctest suite: unit tests per engine unit (tests/unit) and whole-run validation (tests/validation).
file(GLOB RSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(rsph_unit_tests unit/main.cpp ${RSPH_UNIT_TESTS})
target_link_libraries(rsph_unit_tests PRIVATE rsph_engine doctest::doctest rsph_warnings)
target_compile_definitions(rsph_unit_tests PRIVATE RSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME unit COMMAND rsph_unit_tests)
target_compile_definitions(rsph_unit_tests PRIVATE RSPH_BINARY="$<TARGET_FILE:rsph>" RSPH_VERSION_STRING="${PROJECT_VERSION}")
add_dependencies(rsph_unit_tests rsph)

file(GLOB RSPH_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/test_*.cpp)
add_executable(rsph_validation_tests unit/main.cpp ${RSPH_VALIDATION_TESTS})
target_link_libraries(rsph_validation_tests PRIVATE rsph_engine doctest::doctest rsph_warnings)
target_compile_definitions(rsph_validation_tests PRIVATE RSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME validation COMMAND rsph_validation_tests)

# The convergence records (cases/results/convergence.csv, error_regions.csv; made by
# cases/convergence_results.py) state what the runs give: the command of cases/convergence.sh, and
# RSPH's L1 split by waves (cases/error_regions.py) over runs at the same five masses. (The Table 1
# record is checked by the validation test that runs those cases.)
add_test(NAME convergence_run COMMAND rsph converge ${PROJECT_SOURCE_DIR}/cases/shock_tube_test1.yaml --mass 0.006
         --levels 5 --schemes rsph,sph,gsph,gsph-roe,gsph2 --set cfl=0.2 --set rsph.sample_range=0.7 --out ${CMAKE_CURRENT_BINARY_DIR}/convergence)
set(RSPH_REGION_RUNS)
foreach(mass 0.006 0.003 0.0015 0.00075 0.000375)
  add_test(NAME convergence_run_m${mass} COMMAND rsph run ${PROJECT_SOURCE_DIR}/cases/shock_tube_test1.yaml --quiet
           --set mass=${mass} --set cfl=0.2 --set rsph.sample_range=0.7 --out ${CMAKE_CURRENT_BINARY_DIR}/convergence/m${mass})
  set_tests_properties(convergence_run_m${mass} PROPERTIES FIXTURES_SETUP convergence)
  list(APPEND RSPH_REGION_RUNS ${CMAKE_CURRENT_BINARY_DIR}/convergence/m${mass})
endforeach()
set_tests_properties(convergence_run PROPERTIES FIXTURES_SETUP convergence)
add_test(NAME convergence_record COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_convergence_record.py
         ${CMAKE_CURRENT_BINARY_DIR}/convergence/convergence.csv ${RSPH_REGION_RUNS})
set_tests_properties(convergence_record PROPERTIES FIXTURES_REQUIRED convergence)
# The generated tables of the Markdown files are what cases/doc_blocks.py renders from the records
# (and `rsph keys --markdown`); the generator itself on a temporary file.
add_test(NAME doc_blocks COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/doc_blocks.py --check --rsph $<TARGET_FILE:rsph>)
add_test(NAME doc_blocks_self_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/doc_blocks.py --self-test)
# The real clients open a Test 1 run and the small free jet's run (free_jet_cli_1_threads): yt
# through python/rsph_yt.py, ParaView's pvpython by the paths the README documents (see the
# foreach at the end).
add_test(NAME client_run COMMAND rsph run ${PROJECT_SOURCE_DIR}/cases/shock_tube_test1.yaml --quiet
         --out ${CMAKE_CURRENT_BINARY_DIR}/client_run --set output.interval=0.05)
set_tests_properties(client_run PROPERTIES FIXTURES_SETUP client_run)
# The command line writes bitwise the same snapshots, jet-front table and results on 1 and 2
# threads: 27 steps of the coarse free jet (32,000 particles in 16 blocks, gas entering), compared
# dataset by dataset with the tool that bench/compare_builds.sh uses to compare two builds.
foreach(threads 1 2)
  add_test(NAME free_jet_cli_${threads}_threads COMMAND rsph run ${PROJECT_SOURCE_DIR}/cases/free_jet_small.yaml
           --quiet --threads ${threads} --out ${CMAKE_CURRENT_BINARY_DIR}/free_jet_cli_${threads}_threads
           --set t_end=0.01 --set output.interval=0.005)
  set_tests_properties(free_jet_cli_${threads}_threads PROPERTIES FIXTURES_SETUP free_jet_cli_${threads})
endforeach()
add_test(NAME free_jet_cli_bitwise COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/compare_snapshots.py
         ${CMAKE_CURRENT_BINARY_DIR}/free_jet_cli_1_threads ${CMAKE_CURRENT_BINARY_DIR}/free_jet_cli_2_threads)
set_tests_properties(free_jet_cli_bitwise PROPERTIES FIXTURES_REQUIRED "free_jet_cli_1;free_jet_cli_2")
# A finished run recorded for a comparison assembled run by run (cases/free_jet_record.py)
# keeps every snapshot's slab and gives the same table; an unfinished one is refused.
add_test(NAME free_jet_record COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_free_jet_record.py
         ${CMAKE_CURRENT_BINARY_DIR}/free_jet_cli_1_threads)
set_tests_properties(free_jet_record PROPERTIES FIXTURES_REQUIRED free_jet_cli_1)
# The L1 split by waves (cases/error_regions.py) adds up to the engine's L1 with an exact solution of its own.
# case: initial_conditions. A SWIFT-layout IC file written by an h5py script gives bitwise the
# results of the same problem built by the shock_tube case; bad IC files stop with one line.
set(RSPH_IC ${CMAKE_CURRENT_BINARY_DIR}/ic)
add_test(NAME ic_tube_file COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ic/make_tube_ic.py ${RSPH_IC}/tube_ic.h5)
set_tests_properties(ic_tube_file PROPERTIES FIXTURES_SETUP ic_file)
add_test(NAME ic_tube_reference COMMAND rsph run ${CMAKE_CURRENT_SOURCE_DIR}/ic/tube_reference.yaml --quiet
         --out ${RSPH_IC}/reference)
set_tests_properties(ic_tube_reference PROPERTIES FIXTURES_SETUP ic_reference)
add_test(NAME ic_tube_run COMMAND rsph run ${CMAKE_CURRENT_SOURCE_DIR}/ic/tube_ic.yaml --quiet
         --set file=${RSPH_IC}/tube_ic.h5 --out ${RSPH_IC}/from_file)
set_tests_properties(ic_tube_run PROPERTIES FIXTURES_REQUIRED ic_file FIXTURES_SETUP ic_run)
add_test(NAME ic_tube_bitwise COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/compare_snapshots.py
         ${RSPH_IC}/reference ${RSPH_IC}/from_file --summary-keys status,time,steps,conserved,neighbour_rebuilds)
set_tests_properties(ic_tube_bitwise PROPERTIES FIXTURES_REQUIRED "ic_reference;ic_run")
add_test(NAME ic_bad_files COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ic/check_bad_ic.py $<TARGET_FILE:rsph>
         ${RSPH_IC}/bad_files)
# The multi-D suite at its coarsest level, each run against its record and the case's bounds
# (cases/multid_check.py; the records are written by bash cases/multid_suite.sh).
foreach(spec "kelvin_helmholtz|32|--set scheme=rsph --set rsph.seed=0|rsph_s0_n32"
             "gresho|32|--set scheme=rsph --set rsph.seed=0|rsph_s0_n32"
             "sound_wave|32|--set scheme=rsph --set rsph.seed=1|rsph_s1_n32"
             "shear_wave|32|--set scheme=gsph --set gsph.order=2|gsph2_n32"
             "noh|48|--set scheme=rsph --set rsph.seed=0|rsph_s0_n48"
             "sedov|16|--set scheme=gsph --set gsph.order=1|gsph1_n16")
  string(REPLACE "|" ";" parts "${spec}")
  list(GET parts 0 mcase)
  list(GET parts 1 mn)
  list(GET parts 2 msets)
  list(GET parts 3 mrun)
  separate_arguments(msets)
  add_test(NAME multid_${mcase}_run COMMAND rsph run ${PROJECT_SOURCE_DIR}/cases/${mcase}.yaml --quiet --set n=${mn}
           ${msets} --out ${CMAKE_CURRENT_BINARY_DIR}/multid/${mcase}/${mrun})
  set_tests_properties(multid_${mcase}_run PROPERTIES FIXTURES_SETUP multid_${mcase})
  add_test(NAME multid_${mcase} COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/multid_check.py ${mcase}
           ${CMAKE_CURRENT_BINARY_DIR}/multid/${mcase}/${mrun})
  set_tests_properties(multid_${mcase} PROPERTIES FIXTURES_REQUIRED multid_${mcase})
endforeach()
add_test(NAME multid_bad_keys COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_case_keys.py
         $<TARGET_FILE:rsph> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/multid_bad_keys)
add_test(NAME error_regions COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/error_regions.py --check
         ${CMAKE_CURRENT_BINARY_DIR}/client_run)
set_tests_properties(error_regions PROPERTIES FIXTURES_REQUIRED client_run)
# A missing client skips its test (exit 77) with the reason in a note that ctest prints after its
# summary (ctest shows no output of a skipped test): CTestCustom.cmake clears the notes before
# the tests and prints them after. RSPH_YT_PYTHON / RSPH_PVPYTHON pick other interpreters.
set(RSPH_SKIP_NOTES ${PROJECT_BINARY_DIR}/Testing/skip_notes)
string(CONFIGURE [=[
set(CTEST_CUSTOM_PRE_TEST "\"@CMAKE_COMMAND@\" -E rm -rf \"@RSPH_SKIP_NOTES@\"")
set(CTEST_CUSTOM_POST_TEST "\"@CMAKE_COMMAND@\" \"-DNOTES=@RSPH_SKIP_NOTES@\" -P \"@CMAKE_CURRENT_SOURCE_DIR@/clients/print_skip_notes.cmake\"")
]=] RSPH_CTEST_CUSTOM @ONLY)
file(WRITE ${PROJECT_BINARY_DIR}/CTestCustom.cmake "${RSPH_CTEST_CUSTOM}")
foreach(client yt paraview)
  add_test(NAME client_${client} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/clients/check_${client}.py
           ${CMAKE_CURRENT_BINARY_DIR}/client_run ${CMAKE_CURRENT_BINARY_DIR}/free_jet_cli_1_threads)
  set_tests_properties(client_${client} PROPERTIES FIXTURES_REQUIRED "client_run;free_jet_cli_1"
                       SKIP_RETURN_CODE 77 ENVIRONMENT RSPH_SKIP_NOTE=${RSPH_SKIP_NOTES}/client_${client}.txt)
endforeach()
# cmake --install gives a tree whose rsph runs its own case files (tests/scripts/check_install_tree.sh).
add_test(NAME install_tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_install_tree.sh
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_tree)
# Fuzzing (tests/fuzz/README.md): the readers of untrusted input (YAML case files with --set,
# checkpoints as found and as the writer seals them, snapshots) under the deterministic mutation
# harness, 2000 inputs each from a fixed seed; every input of tests/fuzz/regressions/TARGET must
# pass too. Seeds: the committed corpus, the case files, and a checkpoint and snapshots that this
# build's rsph writes (so that the seeds follow the file formats).
add_library(rsph_fuzz_targets STATIC fuzz/targets.cpp)
target_link_libraries(rsph_fuzz_targets PUBLIC rsph_engine PRIVATE rsph_warnings)
add_executable(rsph_fuzz fuzz/harness.cpp)
target_link_libraries(rsph_fuzz PRIVATE rsph_fuzz_targets rsph_warnings)
add_test(NAME fuzz_seeds COMMAND rsph run ${PROJECT_SOURCE_DIR}/cases/shock_tube_test1.yaml --quiet --set mass=0.02
         --set checkpoint.interval=0.05 --set output.interval=0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeds)
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds)
foreach(target yaml checkpoint checkpoint_sealed snapshot)
  add_test(NAME fuzz_smoke_${target} COMMAND rsph_fuzz ${target} --inputs 2000 --seconds 300 --seed 1
           --replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target} --corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}
           --corpus ${PROJECT_SOURCE_DIR}/cases --corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeds
           --crash-dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz_crashes/${target})
  set_tests_properties(fuzz_smoke_${target} PROPERTIES FIXTURES_REQUIRED fuzz_seeds)
endforeach()
# libFuzzer (-DRSPH_FUZZ=ON with clang and ASan, as tests/fuzz/run.sh --libfuzzer configures it;
# ASan's runtime holds the coverage callbacks the other targets need): the same targets.
if(RSPH_FUZZ)
  foreach(target yaml checkpoint checkpoint_sealed snapshot)
    add_executable(rsph_libfuzzer_${target} fuzz/libfuzzer.cpp)
    target_link_libraries(rsph_libfuzzer_${target} PRIVATE rsph_fuzz_targets rsph_warnings)
    target_compile_definitions(rsph_libfuzzer_${target} PRIVATE RSPH_FUZZ_TARGET="${target}")
    target_link_options(rsph_libfuzzer_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# Distributed runs (MPI): the decomposition's parts on 3 ranks, then whole runs on 2-4 ranks x
# 1-2 threads, oversubscribed, bitwise against one rank (tests/mpi/check_rank_invariance.py):
# the six tubes with every scheme, two periodic multi-D cases and the bench's Sod-like box over
# several spatial sorts, and a small free jet with outlet traffic, whose 4-rank checkpoint is
# continued on 2 ranks. Every snapshot of a distributed run is written by its ranks together.
set(RSPH_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_executable(rsph_mpi_tests mpi/test_domain.cpp)
target_link_libraries(rsph_mpi_tests PRIVATE rsph_engine doctest::doctest rsph_warnings)
add_test(NAME mpi_domain COMMAND ${MPIEXEC_EXECUTABLE} -n 3 --oversubscribe --bind-to none $<TARGET_FILE:rsph_mpi_tests>)
set(RSPH_TUBES)
foreach(t 1 2 3 4 5 6)
  list(APPEND RSPH_TUBES --case ${PROJECT_SOURCE_DIR}/cases/shock_tube_test${t}.yaml)
endforeach()
set(RSPH_MPI_CHECK /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_rank_invariance.py $<TARGET_FILE:rsph>)
add_test(NAME mpi_tubes_rsph COMMAND ${RSPH_MPI_CHECK} ${CMAKE_CURRENT_BINARY_DIR}/mpi_tubes_rsph ${RSPH_TUBES}
         --runs 2x1,3x2,4x1 --set scheme=rsph)
add_test(NAME mpi_tubes_sph COMMAND ${RSPH_MPI_CHECK} ${CMAKE_CURRENT_BINARY_DIR}/mpi_tubes_sph ${RSPH_TUBES}
         --runs 2x1,4x2 --set scheme=sph)
add_test(NAME mpi_tubes_gsph COMMAND ${RSPH_MPI_CHECK} ${CMAKE_CURRENT_BINARY_DIR}/mpi_tubes_gsph ${RSPH_TUBES}
         --runs 2x2,3x1 --set scheme=gsph --set gsph.order=1)
add_test(NAME mpi_tubes_gsph2 COMMAND ${RSPH_MPI_CHECK} ${CMAKE_CURRENT_BINARY_DIR}/mpi_tubes_gsph2 ${RSPH_TUBES}
         --runs 2x1,4x1 --set scheme=gsph --set gsph.order=2)
add_test(NAME mpi_kelvin_helmholtz COMMAND ${RSPH_MPI_CHECK} ${CMAKE_CURRENT_BINARY_DIR}/mpi_kh
         --case ${PROJECT_SOURCE_DIR}/cases/kelvin_helmholtz.yaml --runs 2x1,3x2,4x1
         --set n=32 --set t_end=0.2 --set output.interval=0.1)
add_test(NAME mpi_sedov_gsph2 COMMAND ${RSPH_MPI_CHECK} ${CMAKE_CURRENT_BINARY_DIR}/mpi_sedov
         --case ${PROJECT_SOURCE_DIR}/cases/sedov.yaml --runs 2x1,4x1
         --set n=16 --set t_end=0.02 --set output.interval=0.01 --set scheme=gsph --set gsph.order=2)
# The periodic Sod-like box of `rsph bench --jump`, 33 steps: two spatial sorts with migration.
add_test(NAME mpi_bench_jump_rsph COMMAND ${RSPH_MPI_CHECK} ${CMAKE_CURRENT_BINARY_DIR}/mpi_bench_rsph
         --bench "--n 4096 --steps 33 --jump --scheme rsph" --runs 2x1,3x2,4x1)
add_test(NAME mpi_bench_jump_gsph2 COMMAND ${RSPH_MPI_CHECK} ${CMAKE_CURRENT_BINARY_DIR}/mpi_bench_gsph2
         --bench "--n 4096 --steps 33 --jump --scheme gsph2" --runs 2x2,3x1,4x2)
# 40 m box: the jet's head reaches the outlets, so gas leaves and ghosts enter and are deleted.
add_test(NAME mpi_free_jet COMMAND ${RSPH_MPI_CHECK} ${CMAKE_CURRENT_BINARY_DIR}/mpi_free_jet
         --case ${PROJECT_SOURCE_DIR}/cases/free_jet_small.yaml --runs 2x1,4x1
         --set box.x=40 --set box.y=40 --set box.z=40 --set t_end=0.12 --set output.interval=0.04
         --restart-from 4x1 --restart-on 2 --t-split 0.04)
set_tests_properties(mpi_domain mpi_tubes_rsph mpi_tubes_sph mpi_tubes_gsph mpi_tubes_gsph2 mpi_kelvin_helmholtz
                     mpi_sedov_gsph2 mpi_bench_jump_rsph mpi_bench_jump_gsph2 mpi_free_jet PROPERTIES ENVIRONMENT "${RSPH_MPI_ENV}" LABELS mpi)
