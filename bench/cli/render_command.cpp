// `aislebench render [SCENARIO] --episode K -o DIR`: PNG pictures of one episode. The episode
// runs as `run` would; its true path is then replayed through the head camera and the robot's
// perception: camera frames with the detected blobs and their block ids, and a top view of the
// store with the true and the believed (mapped, from odometry) block positions. One function
// per picture, so more pictures can be added beside them.
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <system_error>

#include "bench/cli/commands.hpp"
#include "core/batch/episode.hpp"
#include "core/camera/head_camera.hpp"
#include "core/camera/llvmpipe_settings.hpp"
#include "core/perception/blob_detector.hpp"
#include "core/perception/block_map.hpp"
#include "core/scenario/input_error.hpp"
#include "core/scenario/load.hpp"

namespace ab::cli {
namespace {

struct RenderArgs {
  std::string scenario;
  int episode = 0;
  std::string output;
  std::vector<std::string> sets;
  int every = 25;  // control steps between camera frames (25 x 32 ms = 0.8 s)
};

// What the pictures are drawn from: the scenario, the episode's blocks and its trace.
struct EpisodeReplay {
  const Scenario& scenario;
  std::vector<Block> blocks;
  EpisodeTrace trace;
};

void writePng(const std::filesystem::path& path, const cv::Mat& bgr) {
  if (!cv::imwrite(path.string(), bgr))
    throw InputError(path.string(), 0, "-o", "cannot write the picture");
}

// Camera frames along the true path; detections boxed, labelled with the block they match
// (or '?' for a false positive). Returns the block map built from the odometry pose.
BlockMap writeCameraFrames(const EpisodeReplay& r, int every, const std::filesystem::path& dir) {
  const Scenario& s = r.scenario;
  CameraRenderer renderer(s.robot.camera.width_px, s.robot.camera.height_px);
  renderer.loadScene(s.world, r.blocks);
  HeadCamera camera(renderer, s.robot.camera, s.robot.noise_enabled);
  const BlockLocalizer localizer(s.world, s.robot.camera, s.perception);
  BlockMap map(s.perception.fuse_radius_m);
  Rng rng(1, Stream::Camera);
  const HeadJoints joints = headJoints(s.robot.camera);
  int written = 0;
  for (std::size_t i = 0; i < r.trace.truth.size(); i += static_cast<std::size_t>(every)) {
    std::vector<BlockView> visible;
    const CameraImage img =
        camera.capture(r.trace.truth[i].pose, r.trace.truth[i].t_s, joints, rng, &visible);
    const std::vector<Blob> blobs = detectBlobs(img, s.perception);
    std::vector<ImageDetection> dets;
    for (const Blob& b : blobs) dets.push_back({b.u_px, b.v_px});
    const FrameMatch m = matchDetections(visible, dets);
    cv::Mat rgb(img.height_px, img.width_px, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    cv::resize(bgr, bgr, {}, 4.0, 4.0, cv::INTER_NEAREST);  // 240 x 135 is small to look at
    for (std::size_t d = 0; d < blobs.size(); ++d) {
      if (const auto sighting =
              localizer.locate(r.trace.odometry[i].pose, joints, blobs[d].u_px, blobs[d].v_px))
        map.add(*sighting);
      std::string label = "?";
      for (const auto& [det, block] : m.hits)
        if (det == static_cast<int>(d)) label = std::to_string(block);
      const cv::Rect box(blobs[d].box.x * 4 - 2, blobs[d].box.y * 4 - 2, blobs[d].box.width * 4 + 4,
                         blobs[d].box.height * 4 + 4);
      const cv::Scalar colour = label == "?" ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 0, 255);
      cv::rectangle(bgr, box, colour, 2);
      cv::putText(bgr, label, {box.x, box.y - 4}, cv::FONT_HERSHEY_SIMPLEX, 0.6, colour, 2);
    }
    char name[64];
    std::snprintf(name, sizeof name, "camera_%04d.png", written++);
    writePng(dir / name, bgr);
  }
  return map;
}

// Top view: shelves grey, true blocks green, mapped blocks red crosses, the true path blue and
// the odometry path orange. 50 px per metre, x right, y up.
void writeTopView(const EpisodeReplay& r, const BlockMap& map, const std::filesystem::path& file) {
  const World& w = r.scenario.world;
  constexpr double kScale = 50.0;
  const double x0 = w.floor_center_m[0] - 0.5 * w.floor_size_m[0];
  const double y1 = w.floor_center_m[1] + 0.5 * w.floor_size_m[1];
  cv::Mat img(static_cast<int>(w.floor_size_m[1] * kScale),
              static_cast<int>(w.floor_size_m[0] * kScale), CV_8UC3, cv::Scalar(235, 235, 235));
  auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>((x - x0) * kScale), static_cast<int>((y1 - y) * kScale));
  };
  for (const ShelfUnit& u : w.shelves) {
    const cv::RotatedRect rr(cv::Point2f(px(u.center_m[0], u.center_m[1])),
                             cv::Size2f(static_cast<float>(u.size_m[0] * kScale),
                                        static_cast<float>(u.size_m[1] * kScale)),
                             static_cast<float>(-u.yaw_rad * 180.0 / 3.141592653589793));
    cv::Point2f c[4];
    rr.points(c);
    std::vector<cv::Point> poly(c, c + 4);
    cv::fillConvexPoly(img, poly, cv::Scalar(160, 160, 160));
  }
  auto path = [&](const std::vector<StampedPose2>& poses, const cv::Scalar& colour) {
    for (std::size_t i = 1; i < poses.size(); ++i)
      cv::line(img, px(poses[i - 1].pose.x_m, poses[i - 1].pose.y_m),
               px(poses[i].pose.x_m, poses[i].pose.y_m), colour, 1);
  };
  path(r.trace.truth, cv::Scalar(200, 80, 0));
  path(r.trace.odometry, cv::Scalar(0, 140, 255));
  for (const Block& b : r.blocks)
    cv::circle(img, px(b.center_m[0], b.center_m[1]), 6, cv::Scalar(0, 160, 0), 2);
  for (const MappedBlock& m : map.blocks())
    cv::drawMarker(img, px(m.position_m.x(), m.position_m.y()), cv::Scalar(0, 0, 220),
                   cv::MARKER_CROSS, 12, 2);
  writePng(file, img);
}

int renderCommand(const RenderArgs& args) {
  LoadOptions load;
  for (const std::string& set : args.sets) load.overrides.push_back(parseOverride(set));
  const ScenarioSet set = loadScenario(args.scenario, load);
  const Scenario& s = set.configs.at(0);
  if (args.episode >= s.episodes)
    throw InputError("--episode", 0, "",
                     "episode " + std::to_string(args.episode) + " is beyond the scenario's " +
                         std::to_string(s.episodes) + " episodes");
  std::error_code ec;
  std::filesystem::create_directories(args.output, ec);
  if (ec || !std::filesystem::is_directory(args.output))
    throw InputError(args.output, 0, "-o", "cannot create the output directory");
  // Single-threaded here, before the first GL context: the renderer's environment.
  applyLlvmpipeSettings();
  EpisodeOutput ep = runEpisode(s, 0, args.episode, true);
  if (ep.row.status == EpisodeStatus::Error)
    std::cerr << "aislebench: episode ended with an error: " << ep.row.message << "\n";
  const EpisodeReplay replay{s, drawEpisodeSetup(s, ep.row.seed).blocks, std::move(ep.trace)};
  const std::filesystem::path dir(args.output);
  const BlockMap map = writeCameraFrames(replay, args.every, dir);
  writeTopView(replay, map, dir / "top_view.png");
  return kExitOk;
}

}  // namespace

Command addRenderCommand(CLI::App& app, const Context&) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Write PNG pictures of one episode");
  sub->add_option("scenario", args->scenario,
                  "Scenario YAML file (default: the built-in grocery store)");
  sub->add_option("--episode", args->episode, "Episode K (0-based, as in the CSV)")
      ->required()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("-o,--output", args->output, "Directory for the PNG files")->required();
  sub->add_option("--set", args->sets,
                  "Override a scenario key, e.g. --set perception.detector=hsv")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  sub->add_option("--every", args->every, "Control steps between camera frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return {sub, [args] { return renderCommand(*args); }};
}

}  // namespace ab::cli
