# A project of someone else's that uses an installed glidersim through find_package.
cmake_minimum_required(VERSION 3.20)
project(glidersim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(glidersim 0.13 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE glidersim::sim)
