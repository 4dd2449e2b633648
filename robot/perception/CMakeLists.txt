# robot/perception: the robot's vision software: OpenCV blob detectors, back-projection of blobs to
# block positions with the pinhole model (ab_camera_model, no GL) and the fused block map.
file(GLOB perception_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(perception SOURCES ${perception_sources}
  DEPS ab_camera_model ab_robot ab_geom OpenCV::core OpenCV::imgproc Eigen3::Eigen)
