# The assembly kernels alone (no MPI): built by the main build and by
# kokkos_kernels/standalone/ against threaded Kokkos (benchmarks/run_threads.sh).
add_executable(fempd_bench_kernels bench_kernels.cpp)
target_link_libraries(fempd_bench_kernels PRIVATE fempd_kernels)
target_include_directories(fempd_bench_kernels PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
