# libFuzzer targets for the tool's untrusted inputs, built on their own with clang by
# bench/fuzz/run (not part of the main build): scenario YAML, --set overrides, result CSVs,
# Webots worlds. Each links only the sources it needs, with ASan + UBSan + libFuzzer.
cmake_minimum_required(VERSION 3.22)
project(aislebench_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

set(flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -fno-omit-frame-pointer -g -O1)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
list(APPEND CMAKE_MODULE_PATH ${root}/cmake)
find_package(OpenCVModules 4.6 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(ompl 1.5 REQUIRED)

# The scenario library as the main build makes it, grocery.yaml embedded.
set(grocery_cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_grocery.cpp)
add_custom_command(
  OUTPUT ${grocery_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${root}/scenarios/grocery.yaml -DOUTPUT=${grocery_cpp}
          -P ${root}/sim/scenario/embed_text.cmake
  DEPENDS ${root}/scenarios/grocery.yaml ${root}/sim/scenario/embed_text.cmake VERBATIM)
file(GLOB scenario_sources ${root}/sim/scenario/*.cpp ${root}/webots/importer/*.cpp)
add_library(fuzz_scenario_lib STATIC ${scenario_sources} ${grocery_cpp}
            ${root}/batch/results/csv_reader.cpp ${root}/batch/results/file_io.cpp)
target_include_directories(fuzz_scenario_lib PUBLIC ${root})
target_compile_options(fuzz_scenario_lib PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)

# Scenario validation checks component names and parameters against the built-in registry
# (builtinComponents(), defined by the robot's software in robot/stack), so the targets link the
# robot's software as well. It is not the code under test: built without instrumentation, and
# globbed per folder as the main build does, so a new source or folder dependency of the
# registry shows here as a link error in CI (.ci/run builds and runs these targets).
file(GLOB stack_sources ${root}/robot/api/*.cpp ${root}/sim/score/*.cpp ${root}/robot/arm/*.cpp
     ${root}/robot/perception/*.cpp ${root}/robot/mapping/*.cpp ${root}/robot/planning/*.cpp
     ${root}/robot/stack/*.cpp ${root}/webots/host/*.cpp ${root}/robot/camera/camera_model.cpp
     ${root}/robot/camera/head_kinematics.cpp)
add_library(fuzz_rng_lib STATIC ${root}/robot/rng/rng.cpp ${root}/robot/rng/random_streams.cpp)
target_include_directories(fuzz_rng_lib PUBLIC ${root})
target_compile_options(fuzz_rng_lib PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
add_library(fuzz_stack_lib STATIC ${stack_sources})
target_include_directories(fuzz_stack_lib PUBLIC ${root} ${OMPL_INCLUDE_DIRS})
target_compile_options(fuzz_stack_lib PRIVATE -O1)
# The "webots" robot program locates the controller libraries through these; never run here.
target_compile_definitions(fuzz_stack_lib PRIVATE AB_WEBOTS_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}/webots"
                           AB_INSTALL_LIBDIR="lib")
target_link_libraries(fuzz_stack_lib PUBLIC fuzz_rng_lib Eigen3::Eigen OpenCV::core
                      OpenCV::imgproc OpenCV::imgcodecs ${OMPL_LIBRARIES})
# Linked in this order: the scenario library, the robot's software, the seeding both use.
target_link_libraries(fuzz_scenario_lib PUBLIC fuzz_stack_lib yaml-cpp Eigen3::Eigen)

foreach(name fuzz_scenario_yaml fuzz_set_override fuzz_csv_reader fuzz_webots_import)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${flags})
  target_link_options(${name} PRIVATE ${flags})
  target_link_libraries(${name} PRIVATE fuzz_scenario_lib)
endforeach()
