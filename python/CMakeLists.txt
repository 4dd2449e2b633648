# python/: the pybind11 module. `_aislebench` (the C++ bindings, python/src/) and the pure-Python
# package `aislebench` (python/aislebench/) are put together in <build>/python, so that
# PYTHONPATH=<build>/python imports them, and installed by cmake --install. The same bindings are
# embedded in the command line tool for `--plugin my_controller.py` (ab_python_host): libpython
# stays out of the core and robot-side libraries.

# Debian's python3-numpy and python3-pytest live in the system interpreter's dist-packages; an
# interpreter earlier on PATH (pyenv, a venv) would not see them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
find_package(pybind11 2.6 REQUIRED CONFIG)

# A Python extension is a shared library: everything it links statically must be
# position-independent (the tool's own executable does not care).
set_target_properties(${ab_present} PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(ab_python_dir ${PROJECT_BINARY_DIR}/python)
file(GLOB ab_binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM ab_binding_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/extension_main.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/python_host.cpp)

# The bindings once, for both the extension module and the tool's embedded interpreter.
add_library(ab_python_bindings STATIC ${ab_binding_sources})
set_target_properties(ab_python_bindings PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ab_python_bindings PUBLIC aislebench_core pybind11::headers Python::Module
                      PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(ab_python_bindings PRIVATE ${OMPL_INCLUDE_DIRS})

# pybind11 adds -flto unless the project chose: GCC then notes "using serial compilation of N
# LTRANS jobs" on every build. The bindings are thin; the work is in the static libraries.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()
pybind11_add_module(_aislebench MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/extension_main.cpp)
target_link_libraries(_aislebench PRIVATE ab_python_bindings)
set_target_properties(_aislebench PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ab_python_dir})

# The pure-Python package, copied beside the extension when one of its files changed (a stamp
# file, so that an up-to-date build has no work to do).
file(GLOB ab_python_package CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aislebench/*.py)
set(ab_python_stamp ${CMAKE_CURRENT_BINARY_DIR}/python_package.stamp)
add_custom_command(OUTPUT ${ab_python_stamp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ab_python_dir}/aislebench
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${ab_python_package} ${ab_python_dir}/aislebench/
  COMMAND ${CMAKE_COMMAND} -E touch ${ab_python_stamp}
  DEPENDS ${ab_python_package} COMMENT "aislebench Python package -> ${ab_python_dir}")
add_custom_target(ab_python_package ALL DEPENDS ${ab_python_stamp})
add_dependencies(_aislebench ab_python_package)
# scripts/test runs pytest with the interpreter the module was built for.
file(WRITE ${ab_python_dir}/interpreter "${Python_EXECUTABLE}\n")

# The tool's host for Python plugins: an embedded interpreter with the same bindings built in.
add_library(ab_python_host STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/python_host.cpp)
target_link_libraries(ab_python_host PUBLIC ab_python_bindings PRIVATE pybind11::embed)
target_compile_definitions(ab_python_host PRIVATE AB_PYTHON_DIR="${ab_python_dir}")

set(AISLEBENCH_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the aislebench Python package (relative to the prefix)")
install(TARGETS _aislebench LIBRARY DESTINATION ${AISLEBENCH_PYTHON_INSTALL_DIR})
add_dependencies(installable _aislebench)
install(FILES ${ab_python_package} DESTINATION ${AISLEBENCH_PYTHON_INSTALL_DIR}/aislebench)

# The tool loads .py plugins through the embedded host.
target_compile_definitions(ab_python_host PRIVATE
  AB_PYTHON_INSTALL_DIR="${AISLEBENCH_PYTHON_INSTALL_DIR}")
target_link_libraries(ab_tool PUBLIC ab_python_host)
target_compile_definitions(ab_tool PRIVATE AB_WITH_PYTHON)
add_dependencies(ab_tool ab_python_package)
