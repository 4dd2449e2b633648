# The episode's side of a Webots controller: the channel's host, the controller process and the
# "webots" robot program. Robot side: it reads sensors and commands motors only.
add_library(ab_webots_host STATIC channel_region.cpp controller_process.cpp controller_runtime.cpp
            robot_devices.cpp webots_component.cpp webots_program.cpp)
target_include_directories(ab_webots_host PUBLIC ${ab_include_dirs})
target_link_libraries(ab_webots_host PUBLIC ab_robot ab_arm OpenCV::core OpenCV::imgproc
                      OpenCV::imgcodecs)
target_compile_definitions(ab_webots_host PRIVATE
  AB_WEBOTS_BUILD_DIR="${PROJECT_BINARY_DIR}/webots" AB_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
set_property(GLOBAL APPEND PROPERTY AB_MODULES ab_webots_host)
