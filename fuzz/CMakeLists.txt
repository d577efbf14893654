# libFuzzer harnesses for the readers of untrusted files (see docs/robustness.md).
# Needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DSKYLEAF_BUILD_FUZZERS=ON
# (scripts/fuzz.sh does). Only the reader sources are compiled, instrumented for
# coverage and under ASan + UBSan; the rest of the library is not needed to parse.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SKYLEAF_BUILD_FUZZERS needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}. "
                      "Configure with -DCMAKE_CXX_COMPILER=clang++ or run scripts/fuzz.sh.")
endif()

set(SKYLEAF_FUZZ_SANITIZERS address,undefined)
set(SKYLEAF_READER_SOURCES
  core/error.cpp core/atomic_file.cpp core/number_text.cpp sky/light.cpp sky/lights_io.cpp
  mesh/mesh.cpp mesh/mesh_io.cpp mesh/obj_reader.cpp mesh/ply_reader.cpp mesh/mesh_leaves.cpp
  core/utc_time.cpp core/text_file.cpp weather/epw_reader.cpp
  core/csv_reader.cpp core/time_zone.cpp core/utf8_text.cpp core/name_pattern.cpp
  sky/solar_position.cpp sky/clear_sky.cpp
  weather/decomposition.cpp weather/csv_weather.cpp
  scene/scene_description.cpp scene/scene_json.cpp scene/scene_csv.cpp scene/instance_table.cpp
  scene/sensor_file.cpp
  scatter/triangle_optics.cpp scatter/optics_defaults.cpp scatter/optics_file.cpp scatter/optics_json.cpp
  scatter/optics_csv.cpp
  caribu/caribu_text.cpp caribu/can_label.cpp caribu/can_reader.cpp caribu/caribu_lights.cpp
  caribu/opt_reader.cpp caribu/pattern_reader.cpp)
list(TRANSFORM SKYLEAF_READER_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/src/skyleaf/)

add_library(skyleaf_readers_fuzz STATIC ${SKYLEAF_READER_SOURCES})
target_include_directories(skyleaf_readers_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/include)
target_compile_definitions(skyleaf_readers_fuzz PUBLIC GLM_FORCE_XYZW_ONLY)
# Any UB aborts (no recover), so libFuzzer records it as a crash.
target_compile_options(skyleaf_readers_fuzz PUBLIC -g -O1 -fno-omit-frame-pointer
  -fsanitize=fuzzer-no-link,${SKYLEAF_FUZZ_SANITIZERS} -fno-sanitize-recover=all)
target_link_libraries(skyleaf_readers_fuzz PUBLIC glm::glm date::date date::date-tz
  PRIVATE skyleaf_warnings nlohmann_json::nlohmann_json utf8cpp)

foreach(target obj ply lights epw weather_csv scene instances sensors optics can light opt pattern)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE skyleaf_readers_fuzz skyleaf_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,${SKYLEAF_FUZZ_SANITIZERS})
endforeach()
