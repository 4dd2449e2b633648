# bench/: the speed and memory benchmarks (bench_*.cpp, and the scripts beside them that run the
# tool), and the fuzzers (fuzz/).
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
