# robot/api: the public robot API: RobotKnowledge (store plan, believed model, start, mission),
# the component interfaces with their parameters and registries, the sensor port with its
# readings and the commands.
file(GLOB robot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(robot_sources)
  ab_module(robot SOURCES ${robot_sources} DEPS ab_geom ab_rng)
else()
  ab_header_module(robot DEPS ab_geom ab_rng)
endif()
