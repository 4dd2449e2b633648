// See opencv_threads.hpp.
#include "core/perception/opencv_threads.hpp"

#include <opencv2/core/utility.hpp>

namespace ab {

void runOpenCvSerially() { cv::setNumThreads(1); }

}  // namespace ab
