# bench/: the aislebench command line tool (bench/cli/) and the speed benchmarks (bench_*.cpp).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(aislebench ${cli_sources})
target_link_libraries(aislebench PRIVATE aislebench_core CLI11::CLI11)
target_compile_definitions(aislebench PRIVATE AB_VERSION="${PROJECT_VERSION}")

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE aislebench_core benchmark::benchmark)
endforeach()
