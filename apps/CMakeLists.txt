file(GLOB SKYLEAF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SKYLEAF_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# The CLI is a library too, so tests can drive it without a process per case.
add_library(skyleaf_cli STATIC ${SKYLEAF_CLI_SOURCES})
target_include_directories(skyleaf_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skyleaf_cli PUBLIC skyleaf PRIVATE skyleaf_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(skyleaf_app main.cpp)
set_target_properties(skyleaf_app PROPERTIES OUTPUT_NAME skyleaf RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(skyleaf_app PRIVATE skyleaf_cli skyleaf_warnings)
