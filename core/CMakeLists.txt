# The aislebench core library: one static library per concept folder, so each builds and is
# tested on its own; aislebench_core is all of them together.
# Sources include each other from the project's root ("robot/api/..."); an installed consumer
# includes the same paths from include/aislebench (cmake/install.cmake).
set(ab_include_dirs $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                    $<INSTALL_INTERFACE:include/aislebench>)

function(ab_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(ab_${name} STATIC ${M_SOURCES})
  target_include_directories(ab_${name} PUBLIC ${ab_include_dirs})
  target_link_libraries(ab_${name} PUBLIC ${M_DEPS})
endfunction()

# In dependency order. The robot's software modules (arm, perception, mapping, planning, stack)
# see only robot/api readings and robot/api's RobotKnowledge; scenario, sim and camera are the
# simulator's truth. cmake/robot_wall.cmake fails the configure if a robot-side module links
# the simulator's side, and the robot_wall test fails if one of its sources includes it.
set(ab_modules geom rng io robot score arm perception mapping planning stack scenario sim camera
    batch compare report)
set(ab_present)
foreach(module ${ab_modules})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
    list(APPEND ab_present ab_${module})
  endif()
endforeach()

# Webots' controller API and its channel: the controller's library and the episode's host.
add_subdirectory(webots)
if(TARGET ab_webots_host)
  list(APPEND ab_present ab_webots_host)
endif()

add_library(aislebench_core INTERFACE)
list(REVERSE ab_present)
target_link_libraries(aislebench_core INTERFACE ${ab_present})
set(ab_present ${ab_present} PARENT_SCOPE)  # installed by cmake/install.cmake

include(${PROJECT_SOURCE_DIR}/cmake/robot_wall.cmake)
# The robot API (ab_robot, ab_io) and the robot's software; the robot never grades itself
# (ab_score is the episode's).
ab_check_robot_wall(ROBOT ab_robot ab_io ab_arm ab_perception ab_mapping ab_planning ab_stack
                    ab_webots_host
                    FORBIDDEN ab_scenario ab_sim ab_camera ab_batch ab_compare ab_score ab_report)
