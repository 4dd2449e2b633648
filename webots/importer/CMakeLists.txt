# webots/importer: a Webots project's world file (.wbt) to a scenario: the VRML-like parser, the
# solids' extents and classes, the robot's devices and the YAML it writes (`aislebench import`,
# `run WORLD.wbt`).
file(GLOB importer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(webots_import SOURCES ${importer_sources} DEPS ab_scenario ab_robot ab_geom yaml-cpp)
