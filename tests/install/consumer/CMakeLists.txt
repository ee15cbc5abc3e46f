# A program of one's own built against an installed fempd (tests/install/check_install.sh).
cmake_minimum_required(VERSION 3.20)
project(fempd_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(fempd 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE fempd::fempd_lib)
