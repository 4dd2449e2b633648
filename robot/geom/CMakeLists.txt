# robot/geom: header-only planar geometry (poses, grids), shared by the robot API and the simulator.
ab_header_module(geom DEPS Eigen3::Eigen)
