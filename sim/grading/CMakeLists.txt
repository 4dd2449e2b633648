# sim/grading: an episode graded against the truth: the row's scores from what the program
# reported, the plans against exact shortest paths (and OMPL's benchmark log), and the reach
# analysis of which blocks the arm can take at all.
file(GLOB grading_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(grading SOURCES ${grading_sources}
  DEPS ab_score ab_sim ab_arm ab_mapping ab_planning ab_scenario)
