# The robot_wall test: every project include ("robot/...", <sim/...>, ...) in the robot's side
# names a robot-side header. Run as
#   cmake -DSOURCE_DIR=<repository root> -P cmake/check_robot_includes.cmake
# and fails listing each file:line that includes the simulator's side (sim/, batch/, analysis/,
# tool/, the Webots importer, ...). Two rings:
# - the robot API (robot/api, robot/geom, robot/rng) sees only itself: what a plugin compiles
#   against, and all the package's robot component installs;
# - the robot's software (every other folder of robot/, and webots/host: the "webots" robot
#   program that serves a controller's channel) sees the API, the robot's other folders and the
#   controller channel. It never grades itself: sim/score is the simulator's side.
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)
string(CONCAT project_include "^[ \t]*#[ \t]*include[ \t]*[\"<]"
       "((robot|sim|batch|analysis|webots|tool|tests|bench|python)/[^\">]+)[\">]")
set(api_dirs robot/api robot/geom robot/rng)
set(api_allowed "^robot/(api|geom|rng)/[a-z0-9_]+\\.hpp$")
file(GLOB software_dirs LIST_DIRECTORIES true RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/robot/*")
list(FILTER software_dirs EXCLUDE REGEX "^robot/(api|geom|rng)$")
list(FILTER software_dirs EXCLUDE REGEX "\\.")
list(APPEND software_dirs webots/host)
set(software_allowed "^robot/[a-z_]+/[a-z0-9_]+\\.hpp$"
                     "^webots/(host/[a-z0-9_]+\\.hpp|channel/abwb_channel\\.h)$")
set(violations "")
function(check_dir dir allowed)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/${dir}/*.cpp" "${SOURCE_DIR}/${dir}/*.hpp")
  foreach(src ${sources})
    file(STRINGS "${src}" lines)
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      if(line MATCHES "${project_include}")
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
                      "The robot may see only the robot API's readings and RobotKnowledge "
                      "(robot/api); the robot API only itself, robot/geom and robot/rng.")
endif()
string(REPLACE ";" ", " software_list "${software_dirs}")
message(STATUS "robot wall: the robot API and the robot's software (${software_list}) include "
               "only robot-side headers")
