# sim/world: Box2D world, wheel/sway dynamics (CVODE, or ARKODE's ERKStep), traction, sensors, the
# static ray caster and the simulated arm and gripper against the true blocks (ArmSim).
ab_module(sim
  SOURCES sim_world.cpp arm_sim.cpp drive_ode.cpp traction.cpp load_transfer.cpp static_geometry.cpp ray_caster.cpp lidar_model.cpp
  DEPS ab_scenario ab_arm ab_rng box2d::box2d Eigen3::Eigen SUNDIALS::cvode_shared
       SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
# GCC 12.2's SLP vectorizer drops the rounding of (double)(float)x when it pairs x/y lanes (seen
# in the lidar's float ray end points: -O2 and -O0 differed by float ulps; minimal repro in the
# sim report). Box2D-exact ranges and build-independent results need that rounding, so the SLP
# pass stays off for this module.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(ab_sim PRIVATE -fno-tree-slp-vectorize)
endif()
