# fempd tests: GoogleTest suites mirroring src/ and kokkos_kernels/, each run at
# 1, 2 and 3 MPI ranks (3 catches uneven splits), plus command-line checks.
include(${PROJECT_SOURCE_DIR}/cmake/FempdTesting.cmake)
find_package(GTest REQUIRED)

add_library(fempd_test_support STATIC support/test_support.cpp)
target_include_directories(fempd_test_support PUBLIC support)
target_link_libraries(fempd_test_support PUBLIC fempd_lib GTest::gtest)

fempd_add_gtest(NAME test_kokkos_kernels RANKS 1 2 3 LABELS quick
  SOURCES kokkos_kernels/test_partial_volume.cpp
          kokkos_kernels/test_bond_law_and_elements.cpp
          kokkos_kernels/test_neighbor_list.cpp
          kokkos_kernels/test_coupled_csr.cpp
          kokkos_kernels/test_material_zones.cpp)
fempd_add_gtest(NAME test_scene RANKS 1 2 LABELS quick
  SOURCES scene/test_scene_loader.cpp
          scene/test_scene_docs.cpp)
fempd_add_gtest(NAME test_model RANKS 1 2 3 LABELS quick
  SOURCES model/test_finite_checks.cpp)
fempd_add_gtest(NAME test_app RANKS 1 2 3 4 LABELS quick
  SOURCES app/test_paper_tables.cpp
          app/test_static_bar.cpp
          app/test_rank_invariance.cpp
          app/test_plate2d.cpp
          app/test_matrix_free.cpp
          app/test_balanced_coupling.cpp
          app/test_stability.cpp
          app/test_material_zones.cpp)

# Stress tier: not in the default run (`ctest -L stress`, or tests/stress/run_stress.sh).
fempd_add_gtest(NAME test_stress RANKS 2 LABELS stress
  SOURCES stress/test_stress_roundoff.cpp stress/test_stress_conditioning.cpp stress/dense_spectrum.cpp)
file(MAKE_DIRECTORY ${PROJECT_SOURCE_DIR}/build/stress)

# Every shipped scene runs, alone and on two ranks.
file(GLOB scenes RELATIVE ${PROJECT_SOURCE_DIR}/inputs ${PROJECT_SOURCE_DIR}/inputs/*.yaml)
foreach(scene ${scenes})
  get_filename_component(stem ${scene} NAME_WE)
  fempd_add_cli_test(NAME scene.${stem} RANKS 1 2 LABELS quick
    ARGS run inputs/${scene} --out ${CMAKE_BINARY_DIR}/scene_runs/${stem}-np@NP@
    EXPECT_OUTPUT "e_r")
endforeach()

# The command line and bad input: a clear message and a non-zero exit on every rank.
fempd_add_cli_test(NAME cli.help RANKS 1 ARGS --help EXPECT_OUTPUT "run.*validate")
fempd_add_cli_test(NAME cli.validate RANKS 1 2 ARGS validate inputs/bar1d_table2.yaml
  EXPECT_OUTPUT "scene OK")
fempd_add_cli_test(NAME cli.table2_gamma3 RANKS 2
  ARGS run inputs/bar1d_table2.yaml --set parameters.gamma=3 --out ${CMAKE_BINARY_DIR}/cli_runs/t2g3
  EXPECT_OUTPUT "e_r +x: +2.954210e-04.*FEM force +0.0072040, PD force flux +0.0072120")
fempd_add_cli_test(NAME cli.no_subcommand RANKS 1 2 ARGS EXPECT_FAIL "subcommand")
fempd_add_cli_test(NAME cli.missing_file RANKS 1 2 ARGS run no/such/scene.yaml
  EXPECT_FAIL "cannot open scene file 'no/such/scene.yaml'")
fempd_add_cli_test(NAME cli.unknown_key RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set material.aera=1
  EXPECT_FAIL "unknown scene key 'material.aera' \\(did you mean 'area'\\?\\)")
fempd_add_cli_test(NAME cli.negative_spacing RANKS 1 2
  ARGS validate inputs/bar1d_static.yaml --set domain.spacing=-0.01
  EXPECT_FAIL "'domain.spacing': must be positive")
fempd_add_cli_test(NAME cli.bad_expression RANKS 1 2
  ARGS run inputs/bar1d_table2.yaml --set "job.displacement.u=a0*x^"
  EXPECT_FAIL "job.displacement.u': cannot parse expression")
fempd_add_cli_test(NAME cli.unconstrained RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set "job.constraints=[]"
  EXPECT_FAIL "not enough constraints")
fempd_add_cli_test(NAME cli.horizon_below_spacing RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set peridynamics.m=0.5
  EXPECT_FAIL "below the grid spacing")
fempd_add_cli_test(NAME cli.matrix_not_finite RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set material.E=1e308 --set domain.spacing=0.001
  EXPECT_FAIL "stiffness matrix is not finite \\(NaN or Inf\\) in the row of node 0")
fempd_add_cli_test(NAME cli.numerically_singular RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set "material.zones=[{x: [0.2, 0.3], E: 1e-12}]"
  EXPECT_FAIL "the system is numerically singular")
fempd_add_cli_test(NAME cli.not_converged RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set solver.max_iterations=1 --set solver.restart=1
       --set solver.preconditioner=none
  EXPECT_FAIL "the solve failed: GMRES reached a true relative residual")

# Smoke runs of every benchmark at a tiny size (no timing is asserted anywhere).
fempd_mpi_command(mpi2 2)
add_test(NAME bench.assembly_smoke
         COMMAND ${mpi2} $<TARGET_FILE:fempd_bench_assembly> --dim 2 --nodes 2500 --m 1,3 --repeats 2
                 --naive-m 3 --csv ${CMAKE_BINARY_DIR}/bench_smoke/assembly.csv
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME bench.micro_smoke
         COMMAND $<TARGET_FILE:fempd_micro_kernels> --benchmark_filter=/10000 --benchmark_min_time=0.01
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME bench.sweeps_smoke COMMAND /usr/bin/python3 benchmarks/sweep.py smoke
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/bench_smoke)
set_tests_properties(bench.assembly_smoke bench.sweeps_smoke bench.micro_smoke PROPERTIES PROCESSORS 2 TIMEOUT 300 LABELS quick
  ENVIRONMENT "${FEMPD_TEST_ENV};FEMPD_BENCH_RESULTS=${CMAKE_BINARY_DIR}/bench_smoke")

# The plot script on a fresh run (only where python3-matplotlib is installed).
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE FEMPD_NO_MATPLOTLIB
                OUTPUT_QUIET ERROR_QUIET)
if(FEMPD_NO_MATPLOTLIB EQUAL 0)
  add_test(NAME plot.run_and_plot COMMAND ${CMAKE_COMMAND} -E env ${FEMPD_TEST_ENV} sh -c
           "$<TARGET_FILE:fempd> run inputs/plate2d_patch.yaml --quiet --out ${CMAKE_BINARY_DIR}/plot_test && /usr/bin/python3 scripts/fempd_plot.py ${CMAKE_BINARY_DIR}/plot_test && test -s ${CMAKE_BINARY_DIR}/plot_test/deformed.png && test -s ${CMAKE_BINARY_DIR}/plot_test/out_of_balance.png"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(plot.run_and_plot PROPERTIES LABELS quick TIMEOUT 120)
endif()
