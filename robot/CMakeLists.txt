# robot/: the robot's side. api/ (with geom/ and rng/) is the public robot API a plugin compiles
# against; the rest is the built-in robot software. Nothing here sees the simulator's side
# (cmake/robot_wall.cmake and the robot_wall test check it).
ab_subdirectories(geom rng api arm camera mapping perception planning stack)
