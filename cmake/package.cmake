# `cpack -G DEB` (scripts/package): the Debian package aislebench_VERSION_amd64.deb, made of what
# `cmake --install` installs (cmake/install.cmake, python/CMakeLists.txt) under /usr: the tool, the
# static libraries, the public headers and the CMake package, the Python module in Debian's
# /usr/lib/python3/dist-packages and the shipped scenarios in /usr/share/aislebench. After
# `apt install ./aislebench_*.deb` the tool, `import aislebench` and a plugin's
# `find_package(aislebench)` work with no PATH, PYTHONPATH or prefix set.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aislebench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "aislebench maintainers <aislebench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "deterministic batch benchmark of a simulated TIAGo robot shopping a grocery store")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # aislebench_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries the tool and the Python module load, found by dpkg-shlibdeps...
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# ...and what the CMake package's find_dependency calls and an `import aislebench` need: the
# libraries are static, so a plugin or program links their dependencies itself.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "python3, python3-numpy, pkg-config, libbox2d-dev, libsundials-dev, libeigen3-dev, \
libopencv-core-dev, libopencv-imgproc-dev, libopencv-imgcodecs-dev, libopencv-videoio-dev, \
libompl-dev, libboost-serialization-dev, libboost-filesystem-dev, libboost-system-dev, \
libosmesa6-dev, libyaml-cpp-dev, nlohmann-json3-dev, libtbb-dev, libssl-dev")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "cmake, g++")
# The package holds exactly what is installed; cpack must not build everything (tests and
# benchmarks) first: scripts/package builds the `installable` target, then runs cpack.
set(CPACK_CMAKE_GENERATOR Ninja)
include(CPack)
