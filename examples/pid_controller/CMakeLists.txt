# A controller plugin built against the installed aislebench package's robot API, which needs
# Eigen only (its targets carry C++20).
cmake_minimum_required(VERSION 3.22)
project(pid_controller LANGUAGES CXX)
find_package(aislebench 0.1 REQUIRED COMPONENTS robot)
add_library(pid_controller MODULE pid_controller.cpp)
target_link_libraries(pid_controller PRIVATE aislebench::robot)
