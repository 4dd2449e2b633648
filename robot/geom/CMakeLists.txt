# robot/geom: header-only planar geometry.
add_library(ab_geom INTERFACE)
target_include_directories(ab_geom INTERFACE ${ab_include_dirs})
target_link_libraries(ab_geom INTERFACE Eigen3::Eigen)
