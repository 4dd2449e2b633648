# robot/camera: the head camera as the robot knows it: the pinhole model and the TIAGo head chain
# (no GL), which the robot's perception links. The renderer is the simulator's (sim/camera).
ab_module(camera_model SOURCES camera_model.cpp head_kinematics.cpp DEPS ab_geom Eigen3::Eigen)
