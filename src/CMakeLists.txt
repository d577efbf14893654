# One file per concept; new files are picked up without editing this list.
file(GLOB SKYLEAF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/skyleaf/*.cpp)
add_library(skyleaf STATIC ${SKYLEAF_SOURCES})
target_include_directories(skyleaf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(skyleaf PUBLIC SKYLEAF_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_XYZW_ONLY)
target_link_libraries(skyleaf
  PUBLIC glm::glm TBB::tbb
  PRIVATE skyleaf_warnings embree OpenMeshCore OpenEXR::OpenEXR PNG::PNG nlohmann_json::nlohmann_json Threads::Threads)
