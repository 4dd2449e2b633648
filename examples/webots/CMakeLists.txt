# The C and C++ Webots controllers of examples/webots, built against the installed aislebench
# package's `webots` component (it needs no other package) as a user's would be: a C controller
# links aislebench::Controller (libController), a C++ one aislebench::CppController too, as they
# would link Webots' own libraries.
cmake_minimum_required(VERSION 3.22)
project(aislebench_webots_examples C CXX)
find_package(aislebench REQUIRED COMPONENTS webots)

add_executable(route_driver route_driver/route_driver.c)
target_link_libraries(route_driver PRIVATE aislebench::Controller m)

add_executable(wall_follower wall_follower/wall_follower.cpp)
target_link_libraries(wall_follower PRIVATE aislebench::CppController)
