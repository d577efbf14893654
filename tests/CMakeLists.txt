find_package(GTest REQUIRED)
include(GoogleTest)
# tests/<layer>/ mirrors src/skyleaf/<layer>/; tests/cli/ drives the command, tests/support/
# holds the helpers they share.
file(GLOB SKYLEAF_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
add_executable(skyleaf_tests ${SKYLEAF_TESTS})
target_include_directories(skyleaf_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(skyleaf_tests PRIVATE skyleaf::skyleaf skyleaf_cli skyleaf_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json OpenEXR::OpenEXR netCDF::netcdf)
target_compile_definitions(skyleaf_tests PRIVATE
  SKYLEAF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SKYLEAF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKYLEAF_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  SKYLEAF_BINARY="$<TARGET_FILE:skyleaf_app>")
add_dependencies(skyleaf_tests skyleaf_app)
gtest_discover_tests(skyleaf_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The installed package as a user sees it. Not under the sanitizers: their flags belong
# to this build, not to the installed library's interface.
if(NOT SKYLEAF_SANITIZE)
  add_test(NAME Consumer.InstalledPackage COMMAND ${CMAKE_COMMAND}
    -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(Consumer.InstalledPackage PROPERTIES TIMEOUT 600)
endif()
