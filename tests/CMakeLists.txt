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
          kokkos_kernels/test_families_3d.cpp
          kokkos_kernels/test_rows_3d.cpp
          kokkos_kernels/test_element_rows_3d.cpp
          kokkos_kernels/test_coupled_csr.cpp
          kokkos_kernels/test_lps_rows.cpp
          kokkos_kernels/test_lps_rows_3d.cpp
          kokkos_kernels/test_material_zones.cpp
          kokkos_kernels/test_bond_state.cpp
          kokkos_kernels/test_bond_failure_3d.cpp
          kokkos_kernels/test_bond_softening.cpp
          kokkos_kernels/test_softening_law.cpp
          kokkos_kernels/test_cutouts.cpp
          kokkos_kernels/test_cutouts_3d.cpp
          kokkos_kernels/test_rigid_body_modes.cpp
          kokkos_kernels/test_moment_weights.cpp
          kokkos_kernels/test_column_layout.cpp
          kokkos_kernels/test_region_map.cpp
          kokkos_kernels/test_surface_correction.cpp)
# The kernels alone, on Kokkos without MPI (the same tests run on threads:
# scripts/kokkos_threads.sh).
add_subdirectory(kokkos_kernels/direct)
add_test(NAME kernels.direct COMMAND $<TARGET_FILE:test_kernels_direct>)
set_tests_properties(kernels.direct PROPERTIES LABELS quick)
fempd_add_gtest(NAME test_scene RANKS 1 2 LABELS quick
  SOURCES scene/test_scene_loader.cpp
          scene/test_scene_docs.cpp)
fempd_add_gtest(NAME test_model RANKS 1 2 3 LABELS quick
  SOURCES model/test_finite_checks.cpp
          model/test_resource_estimate.cpp
          model/test_region_growth.cpp
          model/test_partition_counts.cpp
          model/test_fem_coarsening.cpp)
fempd_add_gtest(NAME test_core RANKS 1 2 3 LABELS quick
  SOURCES core/test_collective.cpp
          bc/test_node_selection.cpp
          bc/test_boundary_conditions.cpp
          output/test_output_set.cpp
          output/test_exodus_writer.cpp
          linalg/test_write_system.cpp
          linalg/test_solve_reuse.cpp
          linalg/test_tied_system.cpp
          linalg/test_grid_coarsening.cpp
          linalg/test_geometric_multigrid.cpp)
# The Exodus test reads files back with the Exodus library's own API.
target_include_directories(test_core SYSTEM PRIVATE ${EXODUS_INCLUDE_DIR})
target_link_libraries(test_core PRIVATE ${EXODUS_LIBRARY})
fempd_add_gtest(NAME test_app RANKS 1 2 3 4 LABELS quick
  SOURCES app/test_paper_tables.cpp
          app/test_static_bar.cpp
          app/test_rank_invariance.cpp
          app/test_plate2d.cpp
          app/test_matrix_free.cpp
          app/test_balanced_coupling.cpp
          app/test_stability.cpp
          app/test_material_zones.cpp
          app/test_material_zones_3d.cpp
          app/test_adversarial.cpp
          app/test_cracks.cpp
          app/test_cutouts.cpp
          app/test_cutouts_3d.cpp
          app/test_cube3d.cpp
          app/test_beam3d.cpp
          app/test_surface_correction.cpp
          app/test_fem_coarsening.cpp)
# A 3D static solve refined once: seconds per solve, so not under the sanitizers.
fempd_add_gtest(NAME test_beam3d_refinement RANKS 2 LABELS quick no_sanitize
  SOURCES app/test_beam3d_refinement.cpp)
# The 3D block with state-based PD (seconds per solve: its rows reach two horizons).
fempd_add_gtest(NAME test_beam3d_lps RANKS 1 3 LABELS quick no_sanitize
  SOURCES app/test_beam3d_lps.cpp)
# The 3D slab (about a minute on two ranks, so not under the sanitizers).
fempd_add_gtest(NAME test_fracture_3d RANKS 2 LABELS no_sanitize
  SOURCES app/test_fracture_3d.cpp)
# State-based PD and a growing PD region in the same slab (about two minutes).
fempd_add_gtest(NAME test_fracture_3d_models RANKS 2 LABELS no_sanitize
  SOURCES app/test_fracture_3d_models.cpp)
# Winkler's L-shaped panel in 3D, coarsened (about 20 s on two ranks).
fempd_add_gtest(NAME test_lpanel_3d RANKS 2 LABELS no_sanitize
  SOURCES app/test_lpanel_3d.cpp)
# Crack growth, bond-based and state-based: load-stepped runs of seconds each, on their
# own time budget (the rank-invariance check skips above 3 ranks).
fempd_add_gtest(NAME test_fracture RANKS 1 2 3 LABELS quick
  SOURCES app/test_fracture.cpp
          app/test_lpanel.cpp)
# Stable growth and the calibration of s0: longer runs, on one and two ranks.
fempd_add_gtest(NAME test_fracture_growth RANKS 1 2 LABELS quick
  SOURCES app/test_fracture_growth.cpp)
# Softening bonds: a whole L-panel at dx = 10 (half a minute per rank count), so
# not under the sanitizers (the kernels' own test is test_bond_softening.cpp).
fempd_add_gtest(NAME test_fracture_softening RANKS 1 2 LABELS quick no_sanitize
  SOURCES app/test_fracture_softening.cpp)
# Dissipation control: the snap-back chain (closed form; a second), and the coarse
# centre-cracked plate through its drop (half a minute per rank count, so not under
# the sanitizers).
fempd_add_gtest(NAME test_dissipation_control RANKS 1 2 LABELS quick
  SOURCES app/test_dissipation_control.cpp)
fempd_add_gtest(NAME test_dissipation_control_plate RANKS 1 2 LABELS quick no_sanitize
  SOURCES app/test_dissipation_control_plate.cpp)
fempd_add_gtest(NAME test_state_based RANKS 1 2 3 LABELS quick
  SOURCES app/test_state_based.cpp)

# Stress tier: not in the default run (`ctest -L stress`, or tests/stress/run_stress.sh).
# The sanitizer tier never runs it (tests/sanitize.sh), so its build skips it.
if(NOT FEMPD_SANITIZE)
  fempd_add_gtest(NAME test_stress RANKS 2 LABELS stress
    SOURCES stress/test_stress_roundoff.cpp stress/test_stress_conditioning.cpp stress/dense_spectrum.cpp)
endif()
file(MAKE_DIRECTORY ${PROJECT_SOURCE_DIR}/build/stress)

# Every shipped scene runs, alone and on two ranks. The 3D crack growths take one to
# twenty minutes on two ranks (tests/app/test_fracture_3d.cpp runs the slab whole,
# test_lpanel_3d.cpp the panel coarsened; the 3D strip is a measurement,
# benchmarks/growth_dissipation.py --dim 3): here their first two load steps, through
# the command line and every writer.
file(GLOB scenes RELATIVE ${PROJECT_SOURCE_DIR}/inputs ${PROJECT_SOURCE_DIR}/inputs/*.yaml)
set(heavy_scenes slab3d_fracture lpanel3d_winkler strip3d_stable_crack)
foreach(scene ${scenes})
  get_filename_component(stem ${scene} NAME_WE)
  if(stem IN_LIST heavy_scenes)
    fempd_add_cli_test(NAME scene.${stem} RANKS 1 2 LABELS quick
      ARGS run inputs/${scene} --out ${CMAKE_BINARY_DIR}/scene_runs/${stem}-np@NP@
           --set fracture.load_steps=null --set "fracture.load_factors=[0.1, 0.2]"
      EXPECT_OUTPUT "fracture: 2 load step.*e_r")
  else()
    fempd_add_cli_test(NAME scene.${stem} RANKS 1 2 LABELS quick
      ARGS run inputs/${scene} --out ${CMAKE_BINARY_DIR}/scene_runs/${stem}-np@NP@
      EXPECT_OUTPUT "e_r")
  endif()
endforeach()

# The command line and bad input: a clear message and a non-zero exit on every rank.
# fempd's help first and alone (Kokkos' under --kokkos-help); --version names the stack.
fempd_add_cli_test(NAME cli.help RANKS 1 2 ARGS --help EXPECT_OUTPUT "^fempd: FEM-peridynamics.*run.*validate.*--kokkos-help")
fempd_add_cli_test(NAME cli.run_help RANKS 1 ARGS run --help EXPECT_OUTPUT "^run a scene")
fempd_add_cli_test(NAME cli.kokkos_help RANKS 1 ARGS --kokkos-help EXPECT_OUTPUT "Kokkos command line arguments")
fempd_add_cli_test(NAME cli.version RANKS 1 ARGS --version
  EXPECT_OUTPUT "^fempd [0-9.]+ \\(Trilinos 13[.0-9]*, Kokkos [0-9.]+ [A-Za-z]+, [A-Za-z]")
fempd_add_shell_test(NAME cli.no_belos_chatter RANKS 2
  SCRIPT "mkdir -p @BUILD@/cli_runs && @MPIRUN@ @FEMPD@ run inputs/plate2d_table1.yaml --set parameters.model=coupled --set solver.type=iterative --out @BUILD@/cli_runs/quiet > @BUILD@/cli_runs/quiet.log 2>&1 && ! grep -qi belos @BUILD@/cli_runs/quiet.log && grep -q 'solve: GMRES + geometric' @BUILD@/cli_runs/quiet.log && echo no-chatter"
  EXPECT_OUTPUT "no-chatter")
fempd_add_cli_test(NAME cli.validate RANKS 1 2 ARGS validate inputs/bar1d_table2.yaml
  EXPECT_OUTPUT "scene OK")
fempd_add_cli_test(NAME cli.table2_gamma3 RANKS 2
  ARGS run inputs/bar1d_table2.yaml --set parameters.gamma=3 --out ${CMAKE_BINARY_DIR}/cli_runs/t2g3
  EXPECT_OUTPUT "e_r +x: +2.954210e-04.*FEM force +0.0072040, PD force flux +0.0072120")
# The scenes' `s0: growth` variant takes the R measured for the lattice the other
# variants choose (src/scene/measured_dissipation.cpp): 1.37 for the state-based strip.
fempd_add_cli_test(NAME cli.growth_ratio_follows_the_model RANKS 1 2
  ARGS run inputs/strip2d_stable_crack.yaml --set parameters.s0=growth --set parameters.pd_model=lps
       --set fracture.load_steps=null --set "fracture.load_factors=[0.1]" --out ${CMAKE_BINARY_DIR}/cli_runs/strip_lps_growth-np@NP@
  EXPECT_OUTPUT "s0 = 0.0577[0-9]* from G0 = 0.001, divided by sqrt\\(1.37\\) for growth \\(fracture.dissipation_ratio: measured for state-based 2D, m = 3, nu = 0.2")
fempd_add_cli_test(NAME cli.no_subcommand RANKS 1 2 ARGS EXPECT_FAIL "subcommand")
fempd_add_cli_test(NAME cli.cube_nu RANKS 1 2 ARGS run inputs/cube3d_patch.yaml --set material.nu=0.3
  EXPECT_FAIL "scene key 'material.nu': bond-based PD in 3D has nu = 1/4, got 0.3")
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
fempd_add_cli_test(NAME cli.crack_into_fem RANKS 1 2
  ARGS validate inputs/plate2d_precrack.yaml --set "cracks=[{segment: [[-1, 0], [1.6, 0]]}]"
  EXPECT_FAIL "'cracks\\[0\\].segment': the crack runs through the finite element with lower-left node \\(1.5, -0.05\\)")
fempd_add_cli_test(NAME cli.crack_near_fem RANKS 1 2
  ARGS run inputs/plate2d_precrack.yaml --set "cracks=[{segment: [[-1, 0.4], [1, 0.4]]}]"
  EXPECT_FAIL "'cracks\\[0\\].segment': the crack cuts [0-9]+ bond\\(s\\) between a PD node and a FEM node")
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
add_test(NAME bench.estimate_smoke
         COMMAND /usr/bin/python3 benchmarks/estimate_study.py --smoke --fempd $<TARGET_FILE:fempd>
                 --out ${CMAKE_BINARY_DIR}/bench_smoke/estimate.csv
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME bench.fracture_cost_smoke
         COMMAND /usr/bin/python3 benchmarks/fracture_cost_study.py --spacings 0.2 --repeats 1
                 --fempd $<TARGET_FILE:fempd> --out ${CMAKE_BINARY_DIR}/bench_smoke/fracture_cost.csv
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME bench.round_tolerance_smoke
         COMMAND /usr/bin/python3 benchmarks/round_tolerance_study.py --cases plate_dx02
                 --fempd $<TARGET_FILE:fempd> --out ${CMAKE_BINARY_DIR}/bench_smoke/round_tolerance.csv
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/bench_smoke)
set_tests_properties(bench.assembly_smoke bench.sweeps_smoke bench.micro_smoke bench.estimate_smoke bench.fracture_cost_smoke bench.round_tolerance_smoke PROPERTIES
  PROCESSORS 2 TIMEOUT 300 LABELS quick ENVIRONMENT "${FEMPD_TEST_ENV};FEMPD_BENCH_RESULTS=${CMAKE_BINARY_DIR}/bench_smoke")
# python driving fempd runs
set_tests_properties(bench.sweeps_smoke bench.estimate_smoke bench.fracture_cost_smoke bench.round_tolerance_smoke PROPERTIES LABELS "quick;no_sanitize")

# The plot script on a fresh run (only where python3-matplotlib is installed).
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE FEMPD_NO_MATPLOTLIB
                OUTPUT_QUIET ERROR_QUIET)
if(FEMPD_NO_MATPLOTLIB EQUAL 0)
  add_test(NAME plot.run_and_plot COMMAND ${CMAKE_COMMAND} -E env ${FEMPD_TEST_ENV} sh -c
           "$<TARGET_FILE:fempd> run inputs/plate2d_patch.yaml --quiet --out ${CMAKE_BINARY_DIR}/plot_test && /usr/bin/python3 scripts/fempd_plot.py ${CMAKE_BINARY_DIR}/plot_test && test -s ${CMAKE_BINARY_DIR}/plot_test/deformed.png && test -s ${CMAKE_BINARY_DIR}/plot_test/out_of_balance.png"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(plot.run_and_plot PROPERTIES LABELS quick TIMEOUT 120)
  # A fracture run with a cut-out: the load history and the damage map as well.
  add_test(NAME plot.fracture_run COMMAND ${CMAKE_COMMAND} -E env ${FEMPD_TEST_ENV} sh -c
           "$<TARGET_FILE:fempd> run inputs/lpanel2d_winkler.yaml --quiet --out ${CMAKE_BINARY_DIR}/plot_fracture && /usr/bin/python3 scripts/fempd_plot.py ${CMAKE_BINARY_DIR}/plot_fracture && test -s ${CMAKE_BINARY_DIR}/plot_fracture/load.png && test -s ${CMAKE_BINARY_DIR}/plot_fracture/damage.png && test -s ${CMAKE_BINARY_DIR}/plot_fracture/deformed.png"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(plot.fracture_run PROPERTIES LABELS quick TIMEOUT 120)
endif()

# Adversarial use (docs/stability.md): no hang, no crash, no silent wrong answer,
# no output that looks complete from a run that failed.
fempd_add_cli_test(NAME cli.more_ranks_than_nodes RANKS 4
  ARGS run inputs/bar1d_table2.yaml --set domain.nodes=3 --set "regions.pd=[]" --out ${CMAKE_BINARY_DIR}/cli_runs/few
  EXPECT_FAIL "the grid has 3 nodes, fewer than the 4 MPI ranks")
fempd_add_cli_test(NAME cli.validate_more_ranks_than_nodes RANKS 4
  ARGS validate inputs/bar1d_table2.yaml --set domain.nodes=3 --set "regions.pd=[]"
  EXPECT_FAIL "fewer than the 4 MPI ranks")
fempd_add_cli_test(NAME cli.imposed_not_finite_on_one_rank RANKS 2 3
  ARGS run inputs/bar1d_table2.yaml --set "job.displacement.u=1/(x-0.9)" --out ${CMAKE_BINARY_DIR}/cli_runs/inf
  EXPECT_FAIL "expression '1/\\(x-0.9\\)' is not finite at x = 0.9")
fempd_add_shell_test(NAME cli.scene_on_stdin RANKS 2
  SCRIPT "cat inputs/bar1d_static.yaml | @MPIRUN@ @FEMPD@ run /dev/stdin --out @BUILD@/cli_runs/stdin"
  EXPECT_OUTPUT "verdict: balanced")
fempd_add_cli_test(NAME cli.validate_prints_estimate RANKS 1 2 ARGS validate inputs/bar1d_static.yaml
  EXPECT_OUTPUT "estimate: 101 nodes \\(21 PD\\), 101 dofs, up to 126 bonds")
fempd_add_cli_test(NAME cli.beyond_memory RANKS 1 2
  ARGS validate inputs/bar1d_static.yaml --set domain.spacing=2.5e-9
  EXPECT_FAIL "the run would need more memory than this machine has: 4e\\+08 nodes")
fempd_add_cli_test(NAME cli.alias_bomb RANKS 1 2 ARGS validate tests/data/alias_bomb.yaml
  EXPECT_FAIL "more than 100000 YAML nodes once aliases are expanded")
fempd_add_cli_test(NAME cli.duplicate_key RANKS 1 2 ARGS validate tests/data/duplicate_key.yaml
  EXPECT_FAIL "key 'material.E' is given twice \\(line 8\\)")
fempd_add_cli_test(NAME cli.two_documents RANKS 1 ARGS validate tests/data/two_documents.yaml
  EXPECT_FAIL "holds 2 YAML documents")
fempd_add_shell_test(NAME cli.file_name_not_utf8 RANKS 1
  SCRIPT "f=$(printf '@BUILD@/caf\\351.yaml') && cp inputs/bar1d_static.yaml \"$f\" && @FEMPD@ run \"$f\" --out @BUILD@/cli_runs/latin1"
  EXPECT_FAIL "the scene file name is not valid UTF-8 text")
fempd_add_cli_test(NAME cli.decimal_comma RANKS 1 2 ARGS validate inputs/bar1d_static.yaml --set "job.loads.0.fx=0,5"
  EXPECT_FAIL "'job.loads\\[0\\].fx': '0,5' holds 2 comma-separated values")
fempd_add_cli_test(NAME cli.pd_box_without_node RANKS 1 2
  ARGS validate inputs/bar1d_static.yaml --set "regions.pd=[{x: [0.401, 0.409]}]"
  EXPECT_FAIL "'regions.pd\\[0\\]': the PD region contains no node of the grid")
fempd_add_cli_test(NAME cli.far_from_origin RANKS 1
  ARGS validate inputs/bar1d_static.yaml --set "domain.x=[1e15, 1.000000000000001e15]" --set "regions.pd=[]"
       --set "job.constraints=[]" --set "job.loads=[]"
  EXPECT_FAIL "move the domain nearer the origin")
fempd_add_cli_test(NAME cli.tiny_load RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set job.loads.0.fx=1e-200 --out ${CMAKE_BINARY_DIR}/cli_runs/tiny
  EXPECT_OUTPUT "sum F_ext +x:  1.000000e-200.*verdict: balanced")
fempd_add_cli_test(NAME cli.tolerance_below_round_off RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set solver.tolerance=1e-300 --set solver.max_iterations=1e8
       --out ${CMAKE_BINARY_DIR}/cli_runs/tol
  EXPECT_OUTPUT "loss of accuracy.*below what double-precision residuals reach")
fempd_add_cli_test(NAME cli.stagnation RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set domain.spacing=1e-4 --set solver.preconditioner=none
       --set solver.restart=10 --set solver.max_iterations=1e8 --out ${CMAKE_BINARY_DIR}/cli_runs/creep
  EXPECT_FAIL "solve: 1000 iterations, relative residual.*stagnated: [0-9]+ iterations left the relative residual")
fempd_add_cli_test(NAME cli.unknown_option RANKS 1 2 ARGS run inputs/bar1d_static.yaml --bogus
  EXPECT_FAIL "--bogus")
fempd_add_cli_test(NAME cli.case_without_cases RANKS 1 2 ARGS validate inputs/bar1d_static.yaml --case c
  EXPECT_FAIL "--case c: scene 'inputs/bar1d_static.yaml' has no case variants")
fempd_add_cli_test(NAME cli.belos_misspelt RANKS 1 2
  ARGS validate inputs/bar1d_static.yaml --set "solver.belos={Convergence Tolerence: 1e-3}"
  EXPECT_FAIL "unknown scene key 'solver.belos.Convergence Tolerence': not a parameter of Belos GMRES \\(did you mean 'Convergence Tolerance'\\?\\)")
fempd_add_cli_test(NAME cli.ifpack2_misspelt RANKS 1
  ARGS validate inputs/bar1d_static.yaml --set "solver.ifpack2={'fact: iluk level-of-fil': 1}"
  EXPECT_FAIL "not a parameter of Ifpack2 \\(did you mean 'fact: iluk level-of-fill'\\?\\)")
fempd_add_shell_test(NAME cli.out_empty RANKS 1
  SCRIPT "@FEMPD@ run inputs/bar1d_static.yaml --out ''"
  EXPECT_FAIL "--out: the output folder name is empty")
fempd_add_cli_test(NAME cli.out_is_a_file RANKS 1 2 ARGS run inputs/bar1d_static.yaml --out inputs/bar1d_static.yaml
  EXPECT_FAIL "the output folder 'inputs/bar1d_static.yaml' exists and is not a folder")
fempd_add_shell_test(NAME cli.variant_stays_in_out RANKS 1
  SCRIPT "rm -rf out/variant_escape-.._escape && @FEMPD@ run tests/data/variant_escape.yaml --quiet && test -s out/variant_escape-.._escape/summary.json && echo inside-out"
  EXPECT_OUTPUT "inside-out")
fempd_add_shell_test(NAME cli.no_stale_pieces RANKS 2
  SCRIPT "d=@BUILD@/cli_runs/stale && @MPIRUN@ @FEMPD@ run inputs/plate2d_patch.yaml --quiet --out $d && test -e $d/fempd_1.vtu && test -e $d/fempd.e.2.1 && @FEMPD@ run inputs/bar1d_static.yaml --quiet --out $d && test ! -e $d/fempd_1.vtu && test ! -e $d/fempd.e.2.0 && test ! -e $d/fempd.e.2.1 && test -e $d/fempd.e && grep -q bar1d_static $d/summary.json && echo one-set"
  EXPECT_OUTPUT "one-set")
fempd_add_cli_test(NAME cli.micromodulus_mismatch RANKS 1 2
  ARGS run inputs/bar1d_static.yaml --set peridynamics.micromodulus=1000 --out ${CMAKE_BINARY_DIR}/cli_runs/c1000
  EXPECT_OUTPUT "verdict: out of balance at the transitions.*is 0.45 times the value that matches material.E")
# The output opened by VTK's readers (python3-vtk9): Exodus files and VTU pieces.
fempd_add_shell_test(NAME output.read_with_vtk RANKS 1 2 3
  SCRIPT "d=@BUILD@/cli_runs/vtk_read-np@NP@ && @MPIRUN@ @FEMPD@ run inputs/plate2d_patch.yaml --quiet --out $d && /usr/bin/python3 tests/output/read_with_vtk.py $d @NP@"
  EXPECT_OUTPUT "vtk-read-ok")
# A 3D run: hexahedra in both writers (inputs/cube3d_patch.yaml).
fempd_add_shell_test(NAME output.read_cube_with_vtk RANKS 1 2 3
  SCRIPT "d=@BUILD@/cli_runs/vtk_cube-np@NP@ && @MPIRUN@ @FEMPD@ run inputs/cube3d_patch.yaml --quiet --out $d && /usr/bin/python3 tests/output/read_cube_with_vtk.py $d @NP@"
  EXPECT_OUTPUT "vtk-cube-ok")
# The 3D patch with a cut-out: its hexahedra are in neither file, its nodes in both.
fempd_add_shell_test(NAME output.read_cube_with_vtk_cutout RANKS 1 2
  SCRIPT "d=@BUILD@/cli_runs/vtk_cube_cutout-np@NP@ && @MPIRUN@ @FEMPD@ run inputs/cube3d_patch.yaml --quiet --out $d --set 'domain.cutouts=[{x: [1.5, 2], y: [0, 2], z: [0, 0.5]}]' && /usr/bin/python3 tests/output/read_cube_with_vtk.py $d @NP@ cutout"
  EXPECT_OUTPUT "vtk-cube-ok")
# The 2D patch with a cut-out: its cells are in neither file, its nodes in both.
fempd_add_shell_test(NAME output.read_with_vtk_cutout RANKS 1 2
  SCRIPT "d=@BUILD@/cli_runs/vtk_read_cutout-np@NP@ && @MPIRUN@ @FEMPD@ run inputs/plate2d_patch.yaml --quiet --out $d --set 'domain.cutouts=[{x: [15, 20], y: [0, 5]}]' && /usr/bin/python3 tests/output/read_with_vtk.py $d @NP@ cutout"
  EXPECT_OUTPUT "vtk-read-ok")
# Crack growth's history.csv: a row per load step that summary.json counts, the
# peak where summary.json puts it (the coarse plate of tests/app/test_fracture.cpp).
fempd_add_shell_test(NAME output.fracture_history RANKS 1 2
  SCRIPT "d=@BUILD@/cli_runs/fracture_history-np@NP@ && @MPIRUN@ @FEMPD@ run inputs/plate2d_fracture.yaml --quiet --out $d --set domain.spacing=0.2 --set 'domain.y=[-5.1, 5.1]' --set 'regions.pd=[{x: [-5, 5], y: [-0.8, 0.8]}]' --set 'job.constraints=[{segment: [[-5, 5.1], [5, 5.1]], v: 0.3}, {segment: [[-5, -5.1], [5, -5.1]], v: 0}, {point: [0, -5.1], u: 0}]' && /usr/bin/python3 tests/output/check_history.py $d @NP@"
  EXPECT_OUTPUT "history-ok")
# A load step that breaks more than 1 % of the bonds is named in a warning (the coarse
# plate's crack runs through the width in one step at its peak).
fempd_add_shell_test(NAME cli.fracture_large_step RANKS 2
  SCRIPT "@MPIRUN@ @FEMPD@ run inputs/plate2d_fracture.yaml --out @BUILD@/cli_runs/fracture_large_step --set domain.spacing=0.2 --set 'domain.y=[-5.1, 5.1]' --set 'regions.pd=[{x: [-5, 5], y: [-0.8, 0.8]}]' --set 'job.constraints=[{segment: [[-5, 5.1], [5, 5.1]], v: 0.3}, {segment: [[-5, -5.1], [5, -5.1]], v: 0}, {point: [0, -5.1], u: 0}]' && grep -A1 large_steps @BUILD@/cli_runs/fracture_large_step/summary.json | grep -q '[0-9]' && echo summary-names-them"
  EXPECT_OUTPUT "warning: load step.s. [0-9, ]+ each broke more than 1 % of the bonds.*summary-names-them")
# A pre-cracked plate's damage field, in the VTU and the Exodus files.
fempd_add_shell_test(NAME output.damage_with_vtk RANKS 1 2
  SCRIPT "d=@BUILD@/cli_runs/vtk_damage-np@NP@ && @MPIRUN@ @FEMPD@ run inputs/plate2d_precrack.yaml --quiet --out $d && /usr/bin/python3 tests/output/read_damage_with_vtk.py $d @NP@"
  EXPECT_OUTPUT "damage-read-ok")
add_test(NAME cli.kill_during_writes
         COMMAND /usr/bin/python3 tests/output/kill_during_writes.py $<TARGET_FILE:fempd> ${CMAKE_BINARY_DIR}/cli_runs/killed
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# no_sanitize: process-level checks that gain nothing from ASan (tests/sanitize.sh skips them).
set_tests_properties(cli.kill_during_writes PROPERTIES LABELS "quick;no_sanitize" TIMEOUT 300 ENVIRONMENT "${FEMPD_TEST_ENV}")

# The installed package: cmake --install, then a program of one's own built with
# find_package(fempd) runs a scene (u(1) = F L / (E A) = 0.01).
fempd_mpi_command(install_mpi 1)
add_test(NAME install.find_package
         COMMAND bash tests/install/check_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/install_test ${install_mpi}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(install.find_package PROPERTIES LABELS "quick;no_sanitize" TIMEOUT 600
                     ENVIRONMENT "${FEMPD_TEST_ENV}" PASS_REGULAR_EXPRESSION "u\\(1\\) = 0\\.010000000000")
