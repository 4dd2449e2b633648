# The folder_cycles_demo test: cmake/check_folder_cycles.cmake fails on a tree with a cycle
# (robot/a -> robot/b -> sim/c -> robot/a) made under WORK_DIR, and names the cycle.
#   cmake -DSOURCE_DIR=<repository root> -DWORK_DIR=<scratch folder> -P folder_cycle_demo.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(WRITE "${WORK_DIR}/robot/a/x.hpp" "#include \"robot/b/y.hpp\"\n")
file(WRITE "${WORK_DIR}/robot/b/y.hpp" "#include \"sim/c/z.hpp\"\n")
file(WRITE "${WORK_DIR}/sim/c/z.hpp" "#include \"robot/a/x.hpp\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORK_DIR}
                        -P ${SOURCE_DIR}/cmake/check_folder_cycles.cmake
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "the folder cycle check passed a tree with a cycle")
endif()
if(NOT err MATCHES "robot/a -> robot/b -> sim/c -> robot/a")
  message(FATAL_ERROR "the folder cycle check did not name the cycle:\n${err}")
endif()
message(STATUS "the folder cycle check fails on robot/a -> robot/b -> sim/c -> robot/a")
