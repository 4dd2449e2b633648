# bench/: the aislebench command line tool (tool/) and the speed benchmarks (bench_*.cpp).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
# The pictures of `aislebench render` (map, plans, top view), the scenario-name lookup and the
# run summary as a library of their own, so tests/cli_*_test.cpp can check them without the
# tool.
set(cli_drawing ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_canvas.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_map.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_plans.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_top_view.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/cli/scenario_name.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_summary.cpp)
list(REMOVE_ITEM cli_sources ${cli_drawing})
add_library(ab_cli STATIC ${cli_drawing})
target_link_libraries(ab_cli PUBLIC aislebench_core OpenCV::core OpenCV::imgproc OpenCV::imgcodecs)
add_executable(aislebench ${cli_sources})
# The libraries are linked here too so their version headers are visible to build_info.cpp.
target_link_libraries(aislebench PRIVATE ab_cli aislebench_core CLI11::CLI11 box2d::box2d
                      SUNDIALS::cvode_shared Eigen3::Eigen OpenCV::core OpenCV::videoio TBB::tbb
                      nlohmann_json::nlohmann_json)
target_include_directories(aislebench PRIVATE ${OMPL_INCLUDE_DIRS})

# The commit the build was configured from, for the run manifest (captured at configure time:
# re-run cmake after committing to refresh it; "-dirty" when the tree had changes then).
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
set(AB_GIT_COMMIT ${AB_GIT_COMMIT} PARENT_SCOPE)  # the Python module's manifests say it too
target_compile_definitions(aislebench PRIVATE
  AB_VERSION="${PROJECT_VERSION}"
  AB_GIT_COMMIT="${AB_GIT_COMMIT}"
  AB_BOX2D_VERSION="${box2d_VERSION}"
  AB_YAML_CPP_VERSION="${yaml-cpp_VERSION}"
  AB_OMPL_VERSION="${OMPL_VERSION}"
  AB_OPENCV_VERSION="${OpenCVModules_VERSION}"
  AB_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE aislebench_core benchmark::benchmark)
  # Benchmarks that load a shipped scenario file find it here.
  target_compile_definitions(${name} PRIVATE AB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The plugin-overhead benchmark loads the test plugin that rebuilds the bearing controller.
add_dependencies(bench_plugin_overhead ab_test_plugin_bearing)
target_compile_definitions(bench_plugin_overhead PRIVATE
  AB_BEARING_PLUGIN="$<TARGET_FILE:ab_test_plugin_bearing>")

# The Webots channel's round trip: the benchmark starts this controller (linked against
# libController) as the episode's controller process.
add_executable(bench_webots_channel_controller webots_channel_controller.c)
target_link_libraries(bench_webots_channel_controller PRIVATE Controller m)
add_dependencies(bench_webots_channel bench_webots_channel_controller)
target_compile_definitions(bench_webots_channel PRIVATE
  AB_WEBOTS_BENCH_CONTROLLER="$<TARGET_FILE:bench_webots_channel_controller>")
