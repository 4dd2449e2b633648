# core/io: header-only data crossing the robot boundary.
add_library(ab_io INTERFACE)
target_include_directories(ab_io INTERFACE ${ab_include_dirs})
