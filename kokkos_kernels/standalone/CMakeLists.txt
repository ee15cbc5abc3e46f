# kokkos_kernels/ and its direct tests against a Kokkos of one's own (e.g. with
# OpenMP or Threads: scripts/kokkos_threads.sh builds one from Debian's source
# package and configures this with -DKokkos_ROOT=...). Nothing here needs Trilinos,
# MPI or YAML.
cmake_minimum_required(VERSION 3.20)
project(fempd_kernels_standalone LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Kokkos REQUIRED)
find_package(GTest REQUIRED)
message(STATUS "fempd kernels: Kokkos ${Kokkos_VERSION}, devices ${Kokkos_DEVICES}")

set(FEMPD_KOKKOS_TARGET Kokkos::kokkos)
set(FEMPD_KERNELS_STANDALONE ON)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. kokkos_kernels)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../tests/kokkos_kernels/direct direct_tests)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../benchmarks/kernels kernel_benchmarks)
