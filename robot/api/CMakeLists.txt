# robot/api: the public robot API beside robot/api: RobotKnowledge (store plan, believed model,
# start, mission) and the component interfaces, their parameters and registries.
file(GLOB robot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(robot_sources)
  ab_module(robot SOURCES ${robot_sources} DEPS ab_io ab_geom ab_rng)
else()
  add_library(ab_robot INTERFACE)
  target_include_directories(ab_robot INTERFACE ${ab_include_dirs})
  target_link_libraries(ab_robot INTERFACE ab_io ab_geom ab_rng)
endif()
