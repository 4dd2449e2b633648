# core/stack: the robot's software (odometry, control, missions). Sees only core/io readings.
ab_module(stack
  SOURCES odometry.cpp controller.cpp bearing_controller.cpp pursuit_controller.cpp
          route_follower.cpp robot_stack.cpp
  DEPS ab_scenario ab_io ab_geom)
