cmake_minimum_required(VERSION 3.20)
project(fempd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FEMPD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FEMPD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FEMPD_SANITIZE)
  # Trilinos and MPI stay uninstrumented; fempd's own code is checked.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian packages only (see DEVELOPERS.md for which ones).
find_package(MPI REQUIRED COMPONENTS CXX)
# Debian's Trilinos 13.2 configs: the whole stack comes with trilinos-all-dev.
find_package(Trilinos REQUIRED COMPONENTS Tpetra Belos Ifpack2 Amesos2 MueLu Kokkos Teuchos)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
# Exodus II (Debian's libexodusii-dev ships no CMake or pkg-config file).
find_path(EXODUS_INCLUDE_DIR exodusII.h REQUIRED)
find_library(EXODUS_LIBRARY exoIIv2c REQUIRED)

# Trilinos as one interface target (its own CMake targets carry no usage requirements).
add_library(fempd_trilinos INTERFACE)
target_include_directories(fempd_trilinos SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(fempd_trilinos INTERFACE ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)
# A Trilinos whose Kokkos runs on OpenMP (scripts/trilinos_threads.sh) needs OpenMP in
# every file that includes Kokkos; Debian's has the Serial space only.
if("OPENMP" IN_LIST Kokkos_DEVICES)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_link_libraries(fempd_trilinos INTERFACE OpenMP::OpenMP_CXX)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Device-side physics and loops (no Tpetra, MPI or YAML there).
set(FEMPD_KOKKOS_TARGET fempd_trilinos)
add_subdirectory(kokkos_kernels)

# The problem: scenes, model, boundary conditions, linear algebra, diagnostics, output.
add_library(fempd_lib STATIC
  src/app/fracture_output.cpp
  src/app/load_stepping.cpp
  src/app/softening_step.cpp
  src/app/dissipation_step.cpp
  src/app/run_scene.cpp
  src/bc/boundary_conditions.cpp
  src/bc/node_selection.cpp
  src/core/collective.cpp
  src/core/runtime.cpp
  src/diagnostics/equilibrium.cpp
  src/diagnostics/out_of_balance_force.cpp
  src/linalg/linear_system.cpp
  src/linalg/preconditioner_reuse.cpp
  src/linalg/tied_operator.cpp
  src/linalg/parameter_check.cpp
  src/linalg/parameter_list.cpp
  src/linalg/grid_coarsening.cpp
  src/linalg/precond_geometric.cpp
  src/linalg/precond_muelu.cpp
  src/linalg/solve_direct.cpp
  src/linalg/solve_iterative.cpp
  src/model/bond_window.cpp
  src/model/crack_checks.cpp
  src/model/region_growth.cpp
  src/model/partition_counts.cpp
  src/model/finite_checks.cpp
  src/model/fem_coarsening.cpp
  src/model/model.cpp
  src/model/resource_estimate.cpp
  src/output/console_report.cpp
  src/output/exodus_writer.cpp
  src/output/node_piece.cpp
  src/output/node_table.cpp
  src/output/output_set.cpp
  src/output/summary_json.cpp
  src/output/vtu_writer.cpp
  src/scene/expression.cpp
  src/scene/measured_dissipation.cpp
  src/scene/scene_3d_checks.cpp
  src/scene/scene_loader.cpp
  src/scene/scene_node.cpp
  src/scene/yaml_checks.cpp)
target_include_directories(fempd_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
                                            $<INSTALL_INTERFACE:include/fempd>)
target_link_libraries(fempd_lib PUBLIC fempd_kernels yaml-cpp nlohmann_json::nlohmann_json
  PkgConfig::MUPARSER MPI::MPI_CXX)
target_include_directories(fempd_lib SYSTEM PRIVATE ${EXODUS_INCLUDE_DIR})
target_link_libraries(fempd_lib PRIVATE ${EXODUS_LIBRARY})

add_executable(fempd src/app/main.cpp)
target_link_libraries(fempd PRIVATE fempd_lib CLI11::CLI11)

add_subdirectory(benchmarks)

# `cmake --install build --prefix P`: the program, the libraries, the headers and a
# CMake package, so that find_package(fempd) works for programs of one's own
# (tests/install/ builds one). Off for builds against a Trilinos inside this tree
# (scripts/trilinos_threads.sh), whose include paths an installed package cannot name.
option(FEMPD_INSTALL_RULES "Define the install rules and the exported CMake package" ON)
if(FEMPD_INSTALL_RULES)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS fempd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS fempd_lib fempd_kernels fempd_trilinos EXPORT fempdTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY src/ DESTINATION include/fempd FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY kokkos_kernels/ DESTINATION include/fempd/kokkos_kernels FILES_MATCHING PATTERN "*.hpp")
install(EXPORT fempdTargets NAMESPACE fempd:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fempd)
configure_package_config_file(cmake/fempdConfig.cmake.in ${CMAKE_BINARY_DIR}/fempdConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fempd)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/fempdConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/fempdConfig.cmake ${CMAKE_BINARY_DIR}/fempdConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fempd)
endif()

if(FEMPD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
