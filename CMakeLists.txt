cmake_minimum_required(VERSION 3.18)
project(skyleaf VERSION 0.1.0 LANGUAGES CXX)

option(SKYLEAF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SKYLEAF_BUILD_BENCHMARKS "Build the Google Benchmark suite" OFF)
option(SKYLEAF_WERROR "Treat warnings as errors" OFF)
option(SKYLEAF_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SKYLEAF_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)
option(SKYLEAF_BUILD_PYTHON "Build the Python module skyleaf._skyleaf (needs nanobind in Python_EXECUTABLE)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/warnings.cmake)

find_package(embree 3 REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(glm REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
# Every picture (charts, sky maps, plant renders) is drawn by Cairo: src/skyleaf/report/canvas.cpp.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # libcrypto: SHA-256 of batch manifests
find_package(netCDF REQUIRED)  # per-leaf time series (NetCDF-4)
find_package(date REQUIRED)     # calendar arithmetic and IANA time zones (system tzdata)
find_package(utf8cpp REQUIRED)  # UTF-8 validity of names that reach the JSON summaries

add_subdirectory(src)
add_subdirectory(apps)
if(SKYLEAF_BUILD_PYTHON)
  add_subdirectory(src/skyleaf/python)  # on top of every layer, like apps/
endif()

# cmake --install PREFIX: the library, its headers and a CMake package, so that a C++
# project writes find_package(skyleaf) and links skyleaf::skyleaf (tests/consumer/).
include(CMakePackageConfigHelpers)
set(SKYLEAF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/skyleaf)
install(EXPORT skyleafTargets NAMESPACE skyleaf:: DESTINATION ${SKYLEAF_CMAKE_DIR})
configure_package_config_file(cmake/skyleafConfig.cmake.in
  ${PROJECT_BINARY_DIR}/skyleafConfig.cmake INSTALL_DESTINATION ${SKYLEAF_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/skyleafConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/skyleafConfig.cmake ${PROJECT_BINARY_DIR}/skyleafConfigVersion.cmake
  DESTINATION ${SKYLEAF_CMAKE_DIR})

if(SKYLEAF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SKYLEAF_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SKYLEAF_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
