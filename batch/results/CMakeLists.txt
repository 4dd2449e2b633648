# batch/results: the files a batch writes and reads: the result CSV, the manifest, the row plan
# and its journal (resume), merged shards, traces, and what built the tool.
file(GLOB results_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(results SOURCES ${results_sources}
  DEPS ab_episode ab_plugins ab_scenario ab_score nlohmann_json::nlohmann_json)
# build_info.cpp reads the versions of the libraries the tool is built with from their headers.
include(${PROJECT_SOURCE_DIR}/cmake/build_info.cmake)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/build_info.cpp PROPERTIES
                            COMPILE_DEFINITIONS "${ab_build_info_definitions}")
target_link_libraries(ab_results PRIVATE box2d::box2d SUNDIALS::cvode_shared Eigen3::Eigen
                      OpenCV::core TBB::tbb)
target_include_directories(ab_results PRIVATE ${OMPL_INCLUDE_DIRS})
