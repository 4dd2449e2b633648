# sim/camera: the head camera. ab_camera_model is the pure pinhole model and TIAGo head chain
# (no GL), which the robot's perception links; ab_camera adds the OSMesa renderer and the
# simulated camera with its noise.
add_library(ab_camera_model STATIC camera_model.cpp head_kinematics.cpp)
target_include_directories(ab_camera_model PUBLIC ${ab_include_dirs})
target_link_libraries(ab_camera_model PUBLIC ab_geom Eigen3::Eigen)

ab_module(camera
  SOURCES scene_mesh.cpp part_culling.cpp draw_runs.cpp camera_renderer.cpp llvmpipe_settings.cpp
          block_visibility.cpp head_camera.cpp
  DEPS ab_camera_model ab_scenario ab_score ab_geom ab_rng ab_io PkgConfig::OSMESA
       OpenCV::core OpenCV::imgproc Eigen3::Eigen)
