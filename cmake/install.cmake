# `cmake --install`: the libraries, the headers, the tool, the shipped scenarios and a CMake
# package of three components, so that out-of-tree code says `find_package(aislebench COMPONENTS
# ...)` and finds only what that component needs:
#   robot       aislebench::robot, the robot API a plugin or a RobotProgram is written against
#               (robot/api, robot/geom, robot/rng: position-independent, so a plugin's
#               shared library can link it); needs Eigen only, and only these headers
#   webots      aislebench::Controller and aislebench::CppController, Webots' controller API
#               (webots/controller); needs nothing
#   aislebench  aislebench::aislebench, everything, for programs that load scenarios and run
#               batches; needs every library the tool is built with
# Without COMPONENTS, all three.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# A plugin is a shared library, so what it links statically must be position-independent.
set_target_properties(ab_robot ab_rng PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(aislebench_robot INTERFACE)
target_link_libraries(aislebench_robot INTERFACE ab_robot)
set_target_properties(aislebench_robot PROPERTIES EXPORT_NAME robot)
set_target_properties(aislebench_core PROPERTIES EXPORT_NAME aislebench)
# An installed consumer compiles the headers with the standard they are written in (std::numbers).
target_compile_features(aislebench_robot INTERFACE cxx_std_20)
target_compile_features(aislebench_core INTERFACE cxx_std_20)
add_library(aislebench::robot ALIAS aislebench_robot)
add_library(aislebench::aislebench ALIAS aislebench_core)

# The robot component's folders; their sources include only each other (the robot_wall test
# checks it) and Eigen.
set(ab_robot_installed aislebench_robot ab_robot ab_geom ab_rng)
foreach(folder api geom rng)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/robot/${folder}/
          DESTINATION include/aislebench/robot/${folder} FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(TARGETS ${ab_robot_installed} EXPORT aislebenchRobotTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

set(ab_installed ${ab_present} aislebench_core)
list(REMOVE_ITEM ab_installed ${ab_robot_installed})
install(TARGETS ${ab_installed} EXPORT aislebenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS aislebench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The other libraries' headers (the tool's own are not a library's).
foreach(side robot sim webots batch analysis)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${side}/ DESTINATION include/aislebench/${side}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h" REGEX "/webots/include$" EXCLUDE
          REGEX "/robot/(api|geom|rng)$" EXCLUDE)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/aislebench/scenarios)

set(ab_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/aislebench)
foreach(set aislebenchRobotTargets aislebenchWebotsTargets aislebenchTargets)
  install(EXPORT ${set} NAMESPACE aislebench:: DESTINATION ${ab_cmake_dir})
endforeach()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/aislebenchConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/aislebenchConfig.cmake
                              INSTALL_DESTINATION ${ab_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/aislebenchConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/aislebenchConfig.cmake
              ${PROJECT_BINARY_DIR}/aislebenchConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindOpenCVModules.cmake
        DESTINATION ${ab_cmake_dir})

# `installable`: everything `cmake --install` installs (the tool alone is what scripts/run
# builds), so one command makes the install work: cmake --build build --target installable.
# The Python module adds itself to it (python/CMakeLists.txt).
add_custom_target(installable)
add_dependencies(installable aislebench ${ab_installed} ${ab_robot_installed})
# `cmake --install` and cpack install what is built and do not build the tests first.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
include(${PROJECT_SOURCE_DIR}/cmake/package.cmake)
