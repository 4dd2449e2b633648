# core/stack: the robot's software (odometry, control, missions). Sees only core/io readings.
ab_module(stack SOURCES placeholder.cpp DEPS ab_scenario ab_io ab_geom)
