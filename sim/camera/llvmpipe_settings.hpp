// The Mesa environment the renderer relies on. OSMesa reads it once, when the process creates its
// first GL context, so it is applied at program start (main, a test's or benchmark's setup)
// before any worker thread exists, and the renderer only checks it.
#pragma once

#include <string>

namespace ab {

// GALLIUM_DRIVER=llvmpipe: the pixels depend on the rasteriser (softpipe draws differently).
// LP_NUM_THREADS=0: llvmpipe rasterises in the calling thread instead of starting its own
// threads per context, so a batch of N workers uses N cores, not N x cores.
// GALLIUM_OVERRIDE_CPU_CAPS=sse4.1: llvmpipe compiles its shaders for the CPU it finds, and an
// AVX-512 machine drew other pixels than the same binary restricted to SSE (SSE2 and SSE4.1
// agree), so without the pin a CSV with the camera on would differ between machines.
// Overwrites any values the user had set. Not thread-safe (setenv): call before threads start.
void applyLlvmpipeSettings();

// Empty when the environment holds the settings above, else what is wrong.
std::string llvmpipeSettingsProblem();

}  // namespace ab
