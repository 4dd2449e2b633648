# Tests: one GoogleTest executable per tests/<module>_<topic>_test.cpp, linked against the
# module it tests (the part before the first underscore), registered with CTest.
include(GoogleTest)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The tests that run the built tool (AB_TOOL, tests/tool_runner.hpp) need it built first; they
# carry the CTest label `tool`. Every other test is a dependency of `ab_unit_tests`, the
# sanitizer build's suite (scripts/sanitize: ninja ab_unit_tests, ctest -LE tool).
set(ab_tool_tests e2e_determinism_test e2e_resume_test e2e_autonomous_test e2e_webots_mission_test
                  compare_e2e_test cli_messages_test cli_reach_test report_cli_test
                  plugin_loading_test e2e_webots_controller_test e2e_faults_test
                  cli_way_in_test)
# These run the tool with its test hook (AISLEBENCH_TEST_SIGNAL; aislebench_test_hooks below).
set(ab_hooked_tool_tests e2e_resume_test e2e_faults_test cli_way_in_test)
add_custom_target(ab_unit_tests)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX MATCH "^[a-z]+" module ${name})
  add_executable(${name} ${src})
  if(TARGET ab_${module} AND module MATCHES "^(arm|perception|mapping|planning|stack)$")
    # A test of the robot's software builds its inputs from scenarios (the episode's knowledge).
    target_link_libraries(${name} PRIVATE ab_${module} ab_batch GTest::gtest_main)
  elseif(TARGET ab_${module})
    target_link_libraries(${name} PRIVATE ab_${module} GTest::gtest_main)
  else()
    target_link_libraries(${name} PRIVATE aislebench_core GTest::gtest_main)
  endif()
  if(name IN_LIST ab_hooked_tool_tests)
    set(tool aislebench_test_hooks)
  else()
    set(tool aislebench)
  endif()
  target_compile_definitions(${name} PRIVATE
    AB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AB_TOOL="$<TARGET_FILE:${tool}>")
  if(name IN_LIST ab_tool_tests)
    add_dependencies(${name} ${tool})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS tool)
  else()
    add_dependencies(ab_unit_tests ${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# The robot wall: no source of the robot's software includes a header of the simulator's side.
add_test(NAME robot_wall
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_robot_includes.cmake)
# No cycle between folders, and the check finds one in a tree made with one.
add_test(NAME folder_cycles
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_folder_cycles.cmake)
add_test(NAME folder_cycles_demo
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/folder_cycle_demo
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/support/folder_cycle_demo.cmake)
# The plugin ABI: the plugin headers' digest matches the one recorded for AISLEBENCH_PLUGIN_ABI.
add_test(NAME robot_abi
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_robot_abi.cmake)

# The tool with a test hook (tests/support/signal_test_hook.*): AISLEBENCH_TEST_SIGNAL makes `run`
# signal itself after its N-th row, so the signal tests do not depend on time; the shipped tool
# has no such hook. The tests that interrupt a batch and scripts/chaos run this one.
add_executable(aislebench_test_hooks ${PROJECT_SOURCE_DIR}/tool/main.cpp
                                     support/signal_test_hook.cpp)
target_link_libraries(aislebench_test_hooks PRIVATE ab_tool)

# A test-only preload: a thread started before main with signals unblocked (what a
# multi-threaded OpenBLAS does), to show Ctrl-C still reaches the runner (e2e_resume_test) and
# that isolated workers are then started afresh instead of forked (e2e_faults_test).
add_library(ab_test_foreign_thread SHARED support/foreign_thread_preload.cpp)
target_link_libraries(ab_test_foreign_thread PRIVATE Threads::Threads)
foreach(test e2e_resume_test e2e_faults_test)
  add_dependencies(${test} ab_test_foreign_thread)
  target_compile_definitions(${test} PRIVATE
    AB_FOREIGN_THREAD_PRELOAD="$<TARGET_FILE:ab_test_foreign_thread>")
endforeach()

# Test plugins (shared libraries built from the robot API's headers only, as a user's would be)
# for tests/plugin_loading_test.cpp.
add_library(ab_test_plugin_bearing MODULE plugins/bearing_plugin.cpp)
target_include_directories(ab_test_plugin_bearing PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ab_test_plugin_bearing PRIVATE Eigen3::Eigen)
set(ab_test_plugins ab_test_plugin_bearing)
add_library(ab_test_plugin_parts MODULE plugins/parts_plugin.cpp)
target_include_directories(ab_test_plugin_parts PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ab_test_plugin_parts PRIVATE Eigen3::Eigen)
list(APPEND ab_test_plugins ab_test_plugin_parts)
foreach(kind BAD_ABI DUPLICATE NOT_A_PLUGIN THROWING NAN RANDOM)
  string(TOLOWER ${kind} lower)
  add_library(ab_test_plugin_${lower} MODULE plugins/bad_plugins.cpp)
  target_include_directories(ab_test_plugin_${lower} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(ab_test_plugin_${lower} PRIVATE Eigen3::Eigen)
  target_compile_definitions(ab_test_plugin_${lower} PRIVATE AB_${kind})
  list(APPEND ab_test_plugins ab_test_plugin_${lower})
endforeach()
# The fault-injection program for isolation's tests and scripts/chaos.
add_library(ab_test_plugin_chaos MODULE plugins/chaos_plugin.cpp)
target_include_directories(ab_test_plugin_chaos PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ab_test_plugin_chaos PRIVATE Eigen3::Eigen)
list(APPEND ab_test_plugins ab_test_plugin_chaos)
add_dependencies(e2e_faults_test ab_test_plugin_chaos)
target_compile_definitions(e2e_faults_test PRIVATE
  AB_CHAOS_PLUGIN="$<TARGET_FILE:ab_test_plugin_chaos>")
add_dependencies(plugin_loading_test ${ab_test_plugins})
target_compile_definitions(plugin_loading_test PRIVATE
  AB_PLUGIN_DIR="$<TARGET_FILE_DIR:ab_test_plugin_bearing>")

# The Webots controller library (webots/controller) against a test-only fake episode
# (tests/webots/webots_fake_episode.*): test controllers in C and C++ (tests/webots/controllers/)
# and, in tests/python/test_webots_controller.py, Python through abwb_fake_episode.
add_executable(abwb_test_c_controller webots/controllers/c_controller.c)
target_link_libraries(abwb_test_c_controller PRIVATE Controller)
add_executable(abwb_test_cpp_controller webots/controllers/cpp_controller.cpp)
target_link_libraries(abwb_test_cpp_controller PRIVATE CppController)
add_executable(abwb_fake_episode webots/webots_fake_episode_main.cpp webots/webots_fake_episode.cpp)
target_include_directories(abwb_fake_episode PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(abwb_fake_episode PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(abwb_fake_episode Controller abwb_test_c_controller)
foreach(test webots_controller_c_test webots_controller_cpp_test)
  target_sources(${test} PRIVATE webots/webots_fake_episode.cpp)
  add_dependencies(${test} Controller abwb_test_c_controller abwb_test_cpp_controller)
  target_compile_definitions(${test} PRIVATE
    AB_WEBOTS_C_CONTROLLER="$<TARGET_FILE:abwb_test_c_controller>"
    AB_WEBOTS_CPP_CONTROLLER="$<TARGET_FILE:abwb_test_cpp_controller>")
endforeach()

# The episode's side of Webots controllers: the host against a scripted robot
# (webots_host_conventions_test), and the examples' C and C++ controllers built in-tree for the
# tool's end-to-end tests (e2e_webots_controller_test; scripts/test-examples builds them against
# the installed package).
add_dependencies(webots_host_conventions_test Controller)
add_executable(abwb_example_route_driver
               ${PROJECT_SOURCE_DIR}/examples/webots/route_driver/route_driver.c)
target_link_libraries(abwb_example_route_driver PRIVATE Controller m)
add_executable(abwb_example_wall_follower
               ${PROJECT_SOURCE_DIR}/examples/webots/wall_follower/wall_follower.cpp)
target_link_libraries(abwb_example_wall_follower PRIVATE CppController)
add_dependencies(e2e_webots_controller_test Controller abwb_example_route_driver
                 abwb_example_wall_follower)
target_compile_definitions(e2e_webots_controller_test PRIVATE
  AB_ROUTE_DRIVER="$<TARGET_FILE:abwb_example_route_driver>"
  AB_WALL_FOLLOWER="$<TARGET_FILE:abwb_example_wall_follower>")

# The Debian package (cpack -G DEB), unpacked in a throwaway root: tool, Python module, plugin.
if(AISLEBENCH_PYTHON)
  add_test(NAME package_deb
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(package_deb PROPERTIES LABELS tool TIMEOUT 900)
endif()
