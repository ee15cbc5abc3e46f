# Benchmarks: whole-phase timings as executables (run by benchmarks/*.sh).
add_executable(fempd_bench_assembly bench_assembly.cpp naive_assembly.cpp)
target_link_libraries(fempd_bench_assembly PRIVATE fempd_lib)
target_include_directories(fempd_bench_assembly PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

find_package(benchmark REQUIRED)
add_executable(fempd_micro_kernels micro_kernels.cpp)
target_link_libraries(fempd_micro_kernels PRIVATE fempd_lib benchmark::benchmark)
add_subdirectory(kernels)

add_executable(fempd_bench_resolve bench_resolve.cpp)
target_link_libraries(fempd_bench_resolve PRIVATE fempd_lib)
target_include_directories(fempd_bench_resolve PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
