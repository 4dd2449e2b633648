# robot/mapping: occupancy grids from lidar, the true map, Monte Carlo localisation and frontier
# exploration. The robot's software: it sees only robot/api readings and scenario parameters.
file(GLOB mapping_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(mapping SOURCES ${mapping_sources}
  DEPS ab_robot ab_geom ab_rng Eigen3::Eigen OpenCV::core OpenCV::imgproc)
