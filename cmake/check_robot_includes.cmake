# The robot_wall test: every #include "core/..." or <core/...> in the robot's side names a
# robot-side header. Run as
#   cmake -DSOURCE_DIR=<repository root> -P cmake/check_robot_includes.cmake
# and fails listing each file:line that includes the simulator's side (scenario, sim, camera
# renderer, batch, score, compare, ...). Two rings:
# - the robot API (robot/api, robot/api, robot/geom, robot/rng) sees only itself: what a plugin
#   compiles against, and all the package's robot component installs;
# - the robot's software (robot/arm, perception, mapping, planning, stack) sees the API, its
#   own modules and the camera's pinhole model and head kinematics (no renderer). It never
#   grades itself: sim/score is the simulator's side.
set(api_dirs robot io geom rng)
set(api_allowed "^core/(io|robot|geom|rng)/[a-z0-9_]+\\.hpp$")
# - the Webots controllers' host (webots/host) is robot software too: it sees the API, the
#   arm's model and the controller channel.
set(software_dirs arm perception mapping planning stack webots/host)
set(software_allowed
    "^core/(arm|perception|mapping|planning|stack|io|robot|geom|rng)/[a-z0-9_]+\\.hpp$"
    "^sim/camera/(camera_model|head_kinematics)\\.hpp$"
    "^webots/(host/[a-z0-9_]+\\.hpp|channel/abwb_channel\\.h)$")
set(violations "")
function(check_dir dir allowed)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/core/${dir}/*.cpp" "${SOURCE_DIR}/core/${dir}/*.hpp")
  foreach(src ${sources})
    file(STRINGS "${src}" lines)
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*[\"<](core/[^\">]+)[\">]")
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
  set(violations "${violations}" PARENT_SCOPE)
endfunction()
foreach(dir ${api_dirs})
  check_dir(${dir} "${api_allowed}")
endforeach()
foreach(dir ${software_dirs})
  check_dir(${dir} "${software_allowed}")
endforeach()
if(violations)
  message(FATAL_ERROR "robot wall: the robot's software includes the simulator's side:\n"
                      "${violations}"
                      "The robot may see only robot/api readings and robot/api's RobotKnowledge; "
                      "the robot API only itself, robot/geom and robot/rng.")
endif()
message(STATUS "robot wall: the robot API and the robot's software include only robot-side "
               "headers")
