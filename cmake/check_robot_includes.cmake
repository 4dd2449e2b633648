# The robot_wall test: every #include "core/..." in the robot's software (core/arm, perception,
# mapping, planning, stack) names a robot-side header. Run as
#   cmake -DSOURCE_DIR=<repository root> -P cmake/check_robot_includes.cmake
# and fails listing each file:line that includes the simulator's side (scenario, sim, camera
# renderer, batch, compare). Allowed: the robot's own modules, the robot API (core/io,
# core/robot), plain geometry, seeded random numbers, pure scoring functions and the camera's
# pinhole model and head kinematics (no renderer).
set(robot_dirs arm perception mapping planning stack webots/host)
set(allowed "^core/(arm|perception|mapping|planning|stack|io|robot|geom|rng|score)/[a-z0-9_]+\\.hpp$"
            "^core/camera/(camera_model|head_kinematics)\\.hpp$"
            "^core/webots/(host/[a-z0-9_]+\\.hpp|channel/abwb_channel\\.h)$")
set(violations "")
foreach(dir ${robot_dirs})
  file(GLOB_RECURSE sources "${SOURCE_DIR}/core/${dir}/*.cpp" "${SOURCE_DIR}/core/${dir}/*.hpp")
  foreach(src ${sources})
    file(STRINGS "${src}" lines)
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"(core/[^\"]+)\"")
        set(header "${CMAKE_MATCH_1}")
        set(ok FALSE)
        foreach(pattern ${allowed})
          if(header MATCHES "${pattern}")
            set(ok TRUE)
          endif()
        endforeach()
        if(NOT ok)
          file(RELATIVE_PATH rel "${SOURCE_DIR}" "${src}")
          string(APPEND violations "  ${rel}:${n}: includes ${header}\n")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "robot wall: the robot's software includes the simulator's side:\n"
                      "${violations}"
                      "The robot may see only core/io readings and core/robot's RobotKnowledge.")
endif()
message(STATUS "robot wall: the robot's software includes only robot-side headers")
