# A project outside skyleaf's tree that uses the installed package, as a C++ user would:
# find_package(skyleaf) and link skyleaf::skyleaf. Built and run by run_consumer.cmake.
cmake_minimum_required(VERSION 3.18)
project(skyleaf_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(skyleaf 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE skyleaf::skyleaf)
