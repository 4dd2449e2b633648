// The Mesa environment the renderer relies on. OSMesa reads it once, when the process creates its
// first GL context, so it is applied at program start (main, a test's or benchmark's setup)
// before any worker thread exists, and the renderer only checks it.
#pragma once

#include <string>

namespace ab {

// GALLIUM_DRIVER=llvmpipe: the pixels depend on the rasteriser (softpipe draws differently).
// LP_NUM_THREADS=0: llvmpipe rasterises in the calling thread instead of starting its own
// threads per context, so a batch of N workers uses N cores, not N x cores.
// Overwrites any values the user had set. Not thread-safe (setenv): call before threads start.
void applyLlvmpipeSettings();

// Empty when the environment holds the settings above, else what is wrong.
std::string llvmpipeSettingsProblem();

}  // namespace ab
