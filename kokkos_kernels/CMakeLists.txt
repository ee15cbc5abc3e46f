# The kernels: device-side physics and loops (Kokkos only - no Tpetra, MPI or YAML).
# FEMPD_KOKKOS_TARGET is what brings Kokkos: Debian's Trilinos in the main build
# (fempd_trilinos), a Kokkos of one's own in kokkos_kernels/standalone/ (Kokkos::kokkos).
add_library(fempd_kernels STATIC
  bond_failure.cpp
  bond_softening.cpp
  bond_state.cpp
  cell_list.cpp
  column_layout.cpp
  coupled_csr.cpp
  equilibrium_kernels.cpp
  lps_matrix_free.cpp
  lps_rows.cpp
  matrix_free.cpp
  moment_weights.cpp
  neighbor_list.cpp
  ordered_apply.cpp
  surface_correction.cpp)
# Code outside this folder names a kernel header with its folder
# ("kokkos_kernels/grid.hpp"); the headers here name each other by file.
target_include_directories(fempd_kernels PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
                                                $<INSTALL_INTERFACE:include/fempd>)
target_link_libraries(fempd_kernels PUBLIC ${FEMPD_KOKKOS_TARGET})
