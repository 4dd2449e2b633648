# An out-of-tree program that brings its own RobotProgram and runs batches with it, built
# against the installed aislebench package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<aislebench prefix> && cmake --build build
#   build/waypoint_run <aislebench prefix>/share/aislebench/scenarios/reference-waypoints.yaml out.csv 4
cmake_minimum_required(VERSION 3.22)
project(waypoint_run LANGUAGES CXX)
find_package(aislebench 0.1 REQUIRED COMPONENTS aislebench)
add_executable(waypoint_run waypoint_run.cpp)
target_link_libraries(waypoint_run PRIVATE aislebench::aislebench)
