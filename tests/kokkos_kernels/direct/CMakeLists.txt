# Direct kernel tests: kokkos_kernels/ alone (Kokkos, GoogleTest; no Tpetra, MPI or
# YAML). Built by the main build against Debian's Serial Kokkos and by
# kokkos_kernels/standalone/ against a threaded one (scripts/kokkos_threads.sh).
add_executable(test_kernels_direct
  main.cpp
  digest.cpp
  kernel_problem.cpp
  test_direct_families.cpp
  test_direct_rows.cpp
  test_direct_bonds.cpp
  test_direct_sums.cpp
  test_direct_utilities.cpp)
target_link_libraries(test_kernels_direct PRIVATE fempd_kernels GTest::gtest)
target_include_directories(test_kernels_direct PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

if(FEMPD_KERNELS_STANDALONE)  # only the race check uses it
  add_executable(race_demo race_demo.cpp)
  target_link_libraries(race_demo PRIVATE fempd_kernels)
endif()
