// See opencv_threads.hpp.
#include "robot/perception/opencv_threads.hpp"

#include <opencv2/core/utility.hpp>

namespace ab {

void runOpenCvSerially() { cv::setNumThreads(1); }

}  // namespace ab
