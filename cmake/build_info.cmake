# What the build is made from, for the run manifest and --version (batch/results/build_info.cpp).
# The commit is captured at configure time: re-run cmake after committing to refresh it;
# "-dirty" when the tree had changes then.
set(AB_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _ab_commit RESULT_VARIABLE _ab_rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_ab_rc EQUAL 0)
    set(AB_GIT_COMMIT ${_ab_commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE _ab_status
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_ab_status)
      string(APPEND AB_GIT_COMMIT "-dirty")
    endif()
  endif()
endif()
# The definitions build_info.cpp is compiled with.
set(ab_build_info_definitions
  AB_VERSION="${PROJECT_VERSION}"
  AB_GIT_COMMIT="${AB_GIT_COMMIT}"
  AB_BOX2D_VERSION="${box2d_VERSION}"
  AB_YAML_CPP_VERSION="${yaml-cpp_VERSION}"
  AB_OMPL_VERSION="${OMPL_VERSION}"
  AB_OPENCV_VERSION="${OpenCVModules_VERSION}"
  AB_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
