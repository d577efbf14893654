# Google Benchmark suite, built with -DSKYLEAF_BUILD_BENCHMARKS=ON. Every *_bench.cpp
# (and every other .cpp here) is picked up without editing this list; run bash bench/run.sh.
find_package(benchmark REQUIRED)
file(GLOB SKYLEAF_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(skyleaf_bench ${SKYLEAF_BENCHES})
target_link_libraries(skyleaf_bench PRIVATE skyleaf::skyleaf skyleaf_warnings embree benchmark::benchmark)
