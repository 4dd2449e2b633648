// Head-camera speed on one core at the reference project's 240 x 135: OSMesa render, seed and HSV
// detection, and render + detect together (target >= 2000 frames per second), along the north
// aisle. The render + detect runs also report each step's CPU time per frame and the render's
// share, and every run with a render the parts of the scene drawn (of the loaded total) after
// culling. Run on one core: taskset -c 0 bench/bench_camera
#include <benchmark/benchmark.h>
#include <time.h>

#include "robot/perception/blob_detector.hpp"
#include "robot/rng/rng.hpp"
#include "sim/camera/head_camera.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/scenario/load.hpp"

namespace {

// One renderer for the whole benchmark, as one batch worker holds one.
struct Rig {
  ab::Scenario s = ab::loadScenario("").configs.at(0);
  ab::CameraRenderer renderer{s.robot.camera.width_px, s.robot.camera.height_px};
  ab::HeadCamera camera{renderer, s.robot.camera, false};
  ab::Rng rng{1, ab::Stream::Camera};
  ab::HeadJoints joints{0.35, 0.0, -0.35};
  Rig() { renderer.loadScene(s.world, s.world.blocks); }
  // Walks the reference project's north aisle (y = 2.4 .. 3.0, x = -4 .. 8) frame by frame.
  ab::Pose2 pose(std::int64_t i) const {
    const double t = static_cast<double>(i % 600) / 600.0;
    return {-4.0 + 12.0 * t, 2.4 + 0.6 * t, 0.1 * (t - 0.5)};
  }
};

// This thread's CPU time: the split of a frame between render and detect.
double threadCpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Rig& rig() {
  // The benchmark binary is single-threaded; settings first, then the one context.
  static Rig* r = [] {
    ab::applyLlvmpipeSettings();
    return new Rig;
  }();
  return *r;
}

void setCounters(benchmark::State& state, double parts_drawn) {
  const auto n = static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  if (parts_drawn > 0.0) {
    state.counters["parts_drawn"] = parts_drawn / n;
    state.counters["parts"] = static_cast<double>(rig().renderer.partCount());
  }
}

void BM_Render(benchmark::State& state) {
  Rig& r = rig();
  std::int64_t i = 0;
  double drawn = 0.0;
  for (auto _ : state) {
    ab::CameraImage img = r.camera.capture(r.pose(i++), 0.0, r.joints, r.rng);
    benchmark::DoNotOptimize(img.rgb.data());
    drawn += static_cast<double>(r.renderer.partsDrawn());
  }
  setCounters(state, drawn);
}

void detectBench(benchmark::State& state, const char* kind, bool render) {
  Rig& r = rig();
  ab::PerceptionParams p;
  p.detector = kind;
  std::vector<ab::CameraImage> frames;
  for (int k = 0; k < 64; ++k)
    frames.push_back(r.camera.capture(r.pose(k * 9), 0.0, r.joints, r.rng));
  std::int64_t i = 0;
  std::size_t blobs = 0;
  double drawn = 0.0, render_s = 0.0, detect_s = 0.0;
  for (auto _ : state) {
    if (render) {
      const double t0 = threadCpu_s();
      const ab::CameraImage img = r.camera.capture(r.pose(i++), 0.0, r.joints, r.rng);
      const double t1 = threadCpu_s();
      blobs += ab::detectBlobs(img, p).size();
      render_s += t1 - t0;
      detect_s += threadCpu_s() - t1;
      drawn += static_cast<double>(r.renderer.partsDrawn());
    } else {
      blobs += ab::detectBlobs(frames[static_cast<std::size_t>(i++ % 64)], p).size();
    }
  }
  benchmark::DoNotOptimize(blobs);
  setCounters(state, drawn);
  if (render) {
    const auto n = static_cast<double>(state.iterations());
    state.counters["render_us"] = 1e6 * render_s / n;
    state.counters["detect_us"] = 1e6 * detect_s / n;
    state.counters["render_share_%"] = 100.0 * render_s / (render_s + detect_s);
  }
}

void BM_DetectSeed(benchmark::State& s) { detectBench(s, "rgb_box", false); }
void BM_DetectHsv(benchmark::State& s) { detectBench(s, "hsv", false); }
void BM_RenderDetectSeed(benchmark::State& s) { detectBench(s, "rgb_box", true); }
void BM_RenderDetectHsv(benchmark::State& s) { detectBench(s, "hsv", true); }

}  // namespace

BENCHMARK(BM_Render);
BENCHMARK(BM_DetectSeed);
BENCHMARK(BM_DetectHsv);
BENCHMARK(BM_RenderDetectSeed);
BENCHMARK(BM_RenderDetectHsv);
BENCHMARK_MAIN();
