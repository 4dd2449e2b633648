# aislebench: one build for the libraries, the command line tool, tests and benchmarks.
cmake_minimum_required(VERSION 3.22)
project(aislebench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -ffp-contract=off: no fused multiply-add, so results do not depend on what the optimiser fuses.
# -fno-tree-slp-vectorize: GCC 12.2 at -O2 drops the rounding of (double)(float)x when it pairs
# scalar operations (seen in the lidar), so Release and Debug results would differ.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-tree-slp-vectorize)
# GCC 12's -Wrestrict fires inside libstdc++'s own std::string concatenation at -O2 (GCC bug
# 105329, fixed in GCC 13): a false positive in the library header, not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

# GCC's manual: "sanitizers tend to increase the rate of false positive warnings, most notably
# those around -Wmaybe-uninitialized" (seen inside libstdc++'s <regex> at -O1 with ASan), so that
# warning is off in the sanitizer builds only.
option(AISLEBENCH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(AISLEBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# ThreadSanitizer for the parallel runner (scripts/sanitize runs the runner's tests and a -j 4
# batch with it). Cannot be combined with AISLEBENCH_SANITIZE.
option(AISLEBENCH_TSAN "Build with ThreadSanitizer" OFF)
if(AISLEBENCH_TSAN)
  if(AISLEBENCH_SANITIZE)
    message(FATAL_ERROR "AISLEBENCH_TSAN and AISLEBENCH_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(OpenCVModules 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(ompl 1.5 REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of plugin libraries (manifest)

include(cmake/modules.cmake)
# The robot's side (robot/: what runs as the robot and sees only RobotKnowledge and its sensors),
# the simulator's side (sim/: the truth, the episode and its grading), Webots' controller API and
# world importer (webots/), many episodes (batch/), their analysis (analysis/), the tool (tool/).
ab_subdirectories(robot sim webots batch analysis)
get_property(ab_present GLOBAL PROPERTY AB_MODULES)
add_library(aislebench_core INTERFACE)
target_link_libraries(aislebench_core INTERFACE ${ab_present})
include(cmake/robot_wall.cmake)
# The robot API and the robot's software link nothing of the simulator's side; the robot never
# grades itself (ab_score is the episode's).
ab_check_robot_wall(ROBOT ab_robot ab_arm ab_camera_model ab_perception ab_mapping ab_planning
                          ab_stack ab_webots_host
                    FORBIDDEN ab_scenario ab_sim ab_camera ab_score ab_episode ab_grading
                              ab_runner ab_results ab_plugins ab_webots_import ab_compare
                              ab_report)
add_subdirectory(tool)
add_subdirectory(bench)
include(cmake/install.cmake)
# The Python module (python/): bindings, Python components, and .py plugins for the tool.
# Off by default in the sanitizer builds: an ASan/TSan-built extension cannot be imported by the
# system interpreter, which is not built with the sanitizer runtime.
if(AISLEBENCH_SANITIZE OR AISLEBENCH_TSAN)
  set(ab_python_default OFF)
else()
  set(ab_python_default ON)
endif()
option(AISLEBENCH_PYTHON "Build the aislebench Python module and the tool's Python plugins"
       ${ab_python_default})
if(AISLEBENCH_PYTHON)
  add_subdirectory(python)
endif()

enable_testing()
add_subdirectory(tests)
