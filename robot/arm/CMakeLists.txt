# robot/arm: the robot's side of the arm: the analytic TIAGo Steel model, kinematics, IK, timed
# motion, 3D collision tests against the store plan and the grasp state machine (GraspMachine).
# The simulated arm and gripper (ArmSim) are the simulator's: sim/world.
file(GLOB arm_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(arm SOURCES ${arm_sources} DEPS ab_robot ab_geom ab_rng Eigen3::Eigen)
