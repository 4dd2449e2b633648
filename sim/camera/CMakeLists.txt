# sim/camera: the simulated head camera: the OSMesa renderer of the store and the camera with its
# noise, over the pinhole model and head chain the robot knows (robot/camera).

ab_module(camera
  SOURCES scene_mesh.cpp part_culling.cpp draw_runs.cpp camera_renderer.cpp llvmpipe_settings.cpp
          block_visibility.cpp head_camera.cpp
  DEPS ab_camera_model ab_scenario ab_score ab_geom ab_rng PkgConfig::OSMESA
       OpenCV::core OpenCV::imgproc Eigen3::Eigen)
