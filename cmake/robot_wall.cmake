# The wall between the robot's software and the simulator, in two halves:
# - ab_check_robot_wall (at configure time): no robot-side library links a simulator-side one,
#   directly or through any library it links;
# - check_robot_includes.cmake (the robot_wall test): no robot-side source includes a header of
#   the simulator's side.

# Every ab_* target `target` links, transitively, into the variable `out`.
function(_ab_link_closure target out)
  set(seen)
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    if(NOT TARGET ${t} OR t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(libs ${t} INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(libs ${t} LINK_LIBRARIES)
    endif()
    if(libs)
      list(APPEND todo ${libs})
    endif()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

function(ab_check_robot_wall)
  cmake_parse_arguments(W "" "" "ROBOT;FORBIDDEN" ${ARGN})
  foreach(robot ${W_ROBOT})
    _ab_link_closure(${robot} closure)
    foreach(bad ${W_FORBIDDEN})
      if(bad IN_LIST closure)
        message(FATAL_ERROR "robot wall: ${robot} (the robot's software) links ${bad}, the "
                            "simulator's side; the robot may see only the robot API (robot/api)")
      endif()
    endforeach()
  endforeach()
endfunction()
