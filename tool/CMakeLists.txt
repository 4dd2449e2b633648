# tool/: the aislebench command line tool: one file per command, the pictures of `render`, the
# run summary. ab_tool is all of it but main(), so a build of the tool for tests can add a hook
# (tests/support/signal_test_hook.cpp).
file(GLOB tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The pictures of `aislebench render` (map, plans, top view) and the run summary as a library of
# their own, so tests/cli_*_test.cpp can check them without the tool.
set(cli_drawing ${CMAKE_CURRENT_SOURCE_DIR}/render_canvas.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/render_map.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/render_plans.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/render_top_view.cpp
                ${CMAKE_CURRENT_SOURCE_DIR}/run_summary.cpp)
list(REMOVE_ITEM tool_sources ${cli_drawing} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(ab_cli STATIC ${cli_drawing})
target_link_libraries(ab_cli PUBLIC aislebench_core OpenCV::core OpenCV::imgproc OpenCV::imgcodecs)
add_library(ab_tool STATIC ${tool_sources})
target_link_libraries(ab_tool PUBLIC ab_cli aislebench_core CLI11::CLI11 OpenCV::core
                      OpenCV::videoio nlohmann_json::nlohmann_json)
target_include_directories(ab_tool PRIVATE ${OMPL_INCLUDE_DIRS})
add_executable(aislebench main.cpp)
target_link_libraries(aislebench PRIVATE ab_tool)
