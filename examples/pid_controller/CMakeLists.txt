# An out-of-tree controller plugin, built against the installed aislebench package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<aislebench prefix> && cmake --build build
#   aislebench run --plugin build/libpid_controller.so --set control.controller=my_pid
cmake_minimum_required(VERSION 3.22)
project(pid_controller LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(aislebench 0.1 REQUIRED)
add_library(pid_controller MODULE pid_controller.cpp)
target_link_libraries(pid_controller PRIVATE aislebench::robot)
