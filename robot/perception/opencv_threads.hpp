// OpenCV's own thread pool, which the batch runner's workers do not want: each worker already
// holds a core, and OpenCV splitting a 240 x 135 frame over TBB only adds hand-offs.
#pragma once

namespace ab {

// Makes every OpenCV call run in the calling thread (cv::setNumThreads(1)). A process-wide
// setting: call at program start (main, a benchmark's or test's setup) before worker threads
// exist. Results do not change; OpenCV's parallel and serial paths give the same images.
// Measured on the autonomous episode: OpenCV's pool kept a second core 8% busy and the worker
// spent 3.5% of its time yielding to it.
void runOpenCvSerially();

}  // namespace ab
