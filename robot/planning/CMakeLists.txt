# robot/planning: configuration space on a binary grid, exact segment checks, the visibility-graph
# shortest path and seeded OMPL planners and smoothers.
file(GLOB planning_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(planning SOURCES ${planning_sources}
  DEPS ab_robot ab_geom ab_rng Eigen3::Eigen OpenCV::core OpenCV::imgproc
       ${OMPL_LIBRARIES})
target_include_directories(ab_planning PUBLIC ${OMPL_INCLUDE_DIRS})
