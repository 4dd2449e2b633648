# Finds the OpenCV module libraries that Debian ships as small -dev packages
# (libopencv-core-dev, libopencv-imgproc-dev, libopencv-imgcodecs-dev). Those packages carry no
# CMake config (only the full libopencv-dev does), so this defines OpenCV::<module> targets.
find_path(OpenCVModules_INCLUDE_DIR opencv2/core/version.hpp PATH_SUFFIXES opencv4)
find_path(OpenCVModules_CONFIG_DIR opencv2/cvconfig.h PATH_SUFFIXES opencv4
          PATHS /usr/include/${CMAKE_LIBRARY_ARCHITECTURE})
if(OpenCVModules_INCLUDE_DIR)
  file(STRINGS ${OpenCVModules_INCLUDE_DIR}/opencv2/core/version.hpp _ver
       REGEX "#define CV_VERSION_(MAJOR|MINOR|REVISION) ")
  string(REGEX REPLACE ".*MAJOR +([0-9]+).*MINOR +([0-9]+).*REVISION +([0-9]+).*" "\\1.\\2.\\3"
         OpenCVModules_VERSION "${_ver}")
endif()
set(_libs)
foreach(m ${OpenCVModules_FIND_COMPONENTS})
  find_library(OpenCVModules_${m}_LIBRARY opencv_${m})
  list(APPEND _libs OpenCVModules_${m}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVModules
  REQUIRED_VARS OpenCVModules_INCLUDE_DIR OpenCVModules_CONFIG_DIR ${_libs}
  VERSION_VAR OpenCVModules_VERSION)
foreach(m ${OpenCVModules_FIND_COMPONENTS})
  if(OpenCVModules_FOUND AND NOT TARGET OpenCV::${m})
    add_library(OpenCV::${m} UNKNOWN IMPORTED)
    set_target_properties(OpenCV::${m} PROPERTIES
      IMPORTED_LOCATION ${OpenCVModules_${m}_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES "${OpenCVModules_INCLUDE_DIR};${OpenCVModules_CONFIG_DIR}")
  endif()
endforeach()
