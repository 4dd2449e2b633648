# robot/stack: the robot's software (odometry, control, missions). Sees only robot/api readings.
# Its settings headers (*_params.hpp, stack_settings.hpp) are header-only types, which the
# modules it is built from and the scenario include too. Globbed: one file per concept.
file(GLOB stack_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(stack SOURCES ${stack_sources} DEPS ab_arm ab_planning ab_mapping ab_perception ab_camera_model ab_robot ab_geom
  ab_webots_host)
