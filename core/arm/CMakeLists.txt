# core/arm: the analytic TIAGo Steel arm (model, kinematics, IK, timed motion, 3D collision), the
# simulated arm and gripper (ArmSim) and the robot's grasp state machine (GraspMachine).
file(GLOB arm_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(arm SOURCES ${arm_sources} DEPS ab_scenario ab_geom ab_io ab_rng Eigen3::Eigen)
