# Webots' controller API for aislebench, the controller's side:
#  - libController.so (C ABI, Webots' wb_* functions) over the channel of
#    webots/channel/abwb_channel.h;
#  - libCppController.so, as Webots names it: the webots::* classes of
#    webots/include/webots/*.hpp (mostly inline) over libController; a C++ controller links
#    both (-lCppController -lController), a C one Controller only;
#  - the Python package `controller` (webots/python/controller), a ctypes layer over it.
# Build tree: build/webots/lib/libController.so, build/webots/python/controller/,
# build/webots/include/webots/ is webots/include; build/webots/abwb_paths.h gives the
# host both paths. Install: lib/libController.so, include/webots/*.h(pp),
# lib/aislebench/python/controller/.
include(GNUInstallDirs)

set(abwb_build_dir ${PROJECT_BINARY_DIR}/webots)
set(abwb_include_dir ${PROJECT_SOURCE_DIR}/webots/include)
file(GLOB abwb_controller_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(Controller SHARED ${abwb_controller_sources})
target_include_directories(Controller PUBLIC $<BUILD_INTERFACE:${abwb_include_dir}>
                                             $<INSTALL_INTERFACE:include>
                                      PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(Controller PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${abwb_build_dir}/lib
                                            CXX_VISIBILITY_PRESET default)
# The library of a controller process: no sanitizer runtime (a Python controller loads it into
# an uninstrumented interpreter).
target_compile_options(Controller PRIVATE -fno-sanitize=all)
target_link_options(Controller PRIVATE -fno-sanitize=all)

add_library(CppController SHARED ${CMAKE_CURRENT_SOURCE_DIR}/cpp/robot.cpp)
target_link_libraries(CppController PUBLIC Controller)
set_target_properties(CppController PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${abwb_build_dir}/lib)
target_compile_options(CppController PRIVATE -fno-sanitize=all)
target_link_options(CppController PRIVATE -fno-sanitize=all)

# The Python package, copied into the build tree whenever a file of it changes.
set(abwb_python_source ${PROJECT_SOURCE_DIR}/webots/python/controller)
file(GLOB abwb_python_files CONFIGURE_DEPENDS ${abwb_python_source}/*.py)
set(abwb_python_copies)
foreach(file ${abwb_python_files})
  get_filename_component(name ${file} NAME)
  set(copy ${abwb_build_dir}/python/controller/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${file} ${copy}
                     DEPENDS ${file} COMMENT "Copying the Python package controller: ${name}")
  list(APPEND abwb_python_copies ${copy})
endforeach()
add_custom_target(abwb_python_package ALL DEPENDS ${abwb_python_copies})
add_dependencies(Controller abwb_python_package)

# Where the host finds the library and the package (build tree, and relative to the prefix).
set(ABWB_BUILD_LIBRARY ${abwb_build_dir}/lib/libController.so)
set(ABWB_BUILD_PYTHON_DIR ${abwb_build_dir}/python)
set(ABWB_INSTALL_LIBRARY ${CMAKE_INSTALL_LIBDIR}/libController.so)
set(ABWB_INSTALL_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/aislebench/python)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/abwb_paths.h.in ${abwb_build_dir}/abwb_paths.h @ONLY)

# Exported as aislebench::Controller and aislebench::CppController, the package's `webots`
# component (find_package(aislebench COMPONENTS webots)).
install(TARGETS Controller CppController EXPORT aislebenchWebotsTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${abwb_include_dir}/webots DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${abwb_python_files} DESTINATION ${ABWB_INSTALL_PYTHON_DIR}/controller)
