// Head-camera speed on one core at the seed's 240 x 135: OSMesa render, seed and HSV detection,
// and render + detect together (target >= 2000 frames per second), along the north aisle.
#include <benchmark/benchmark.h>

#include "core/camera/head_camera.hpp"
#include "core/camera/llvmpipe_settings.hpp"
#include "core/perception/blob_detector.hpp"
#include "core/rng/rng.hpp"
#include "core/scenario/load.hpp"

namespace {

// One renderer for the whole benchmark, as one batch worker holds one.
struct Rig {
  ab::Scenario s = ab::loadScenario("").configs.at(0);
  ab::CameraRenderer renderer{s.robot.camera.width_px, s.robot.camera.height_px};
  ab::HeadCamera camera{renderer, s.robot.camera, false};
  ab::Rng rng{1, ab::Stream::Camera};
  ab::HeadJoints joints{0.35, 0.0, -0.35};
  Rig() { renderer.loadScene(s.world, s.world.blocks); }
  // Walks the seed's north aisle (y = 2.4 .. 3.0, x = -4 .. 8) frame by frame.
  ab::Pose2 pose(std::int64_t i) const {
    const double t = static_cast<double>(i % 600) / 600.0;
    return {-4.0 + 12.0 * t, 2.4 + 0.6 * t, 0.1 * (t - 0.5)};
  }
};

Rig& rig() {
  // The benchmark binary is single-threaded; settings first, then the one context.
  static Rig* r = [] {
    ab::applyLlvmpipeSettings();
    return new Rig;
  }();
  return *r;
}

void BM_Render(benchmark::State& state) {
  Rig& r = rig();
  std::int64_t i = 0;
  for (auto _ : state) {
    ab::CameraImage img = r.camera.capture(r.pose(i++), 0.0, r.joints, r.rng);
    benchmark::DoNotOptimize(img.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void detectBench(benchmark::State& state, ab::DetectorKind kind, bool render) {
  Rig& r = rig();
  ab::PerceptionParams p;
  p.detector = kind;
  std::vector<ab::CameraImage> frames;
  for (int k = 0; k < 64; ++k)
    frames.push_back(r.camera.capture(r.pose(k * 9), 0.0, r.joints, r.rng));
  std::int64_t i = 0;
  std::size_t blobs = 0;
  for (auto _ : state) {
    if (render) {
      const ab::CameraImage img = r.camera.capture(r.pose(i++), 0.0, r.joints, r.rng);
      blobs += ab::detectBlobs(img, p).size();
    } else {
      blobs += ab::detectBlobs(frames[static_cast<std::size_t>(i++ % 64)], p).size();
    }
  }
  benchmark::DoNotOptimize(blobs);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DetectSeed(benchmark::State& s) { detectBench(s, ab::DetectorKind::Seed, false); }
void BM_DetectHsv(benchmark::State& s) { detectBench(s, ab::DetectorKind::Hsv, false); }
void BM_RenderDetectSeed(benchmark::State& s) { detectBench(s, ab::DetectorKind::Seed, true); }
void BM_RenderDetectHsv(benchmark::State& s) { detectBench(s, ab::DetectorKind::Hsv, true); }

}  // namespace

BENCHMARK(BM_Render);
BENCHMARK(BM_DetectSeed);
BENCHMARK(BM_DetectHsv);
BENCHMARK(BM_RenderDetectSeed);
BENCHMARK(BM_RenderDetectHsv);
BENCHMARK_MAIN();
