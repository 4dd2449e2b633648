# sim/episode: one episode: the robot's knowledge drawn from the scenario, the world a robot
# program is stepped in (its sensor port holds no truth), the stepper, the row it produces and
# the replay frames it keeps.
file(GLOB episode_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(episode SOURCES ${episode_sources}
  DEPS ab_grading ab_sim ab_camera ab_arm ab_mapping ab_stack ab_score ab_scenario)
