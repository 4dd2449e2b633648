// `aislebench render [SCENARIO] [--config K] --episode K -o DIR [--what camera,top,map,plans]`: PNG
// pictures of one episode. The episode runs as `run` would; its true path is then replayed through
// the head camera and the robot's perception: camera frames with the detected blobs and their block
// ids, and a top view of the store with the true and the believed (mapped, from odometry) block
// positions. The map and plan pictures (render_map, render_plans) are drawn from the trace.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <system_error>

#include "robot/api/input_error.hpp"
#include "robot/perception/blob_detector.hpp"
#include "robot/perception/block_map.hpp"
#include "sim/camera/head_camera.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/episode/episode.hpp"
#include "tool/cli_checks.hpp"
#include "tool/command_scenario.hpp"
#include "tool/commands.hpp"
#include "tool/render_canvas.hpp"
#include "tool/render_map.hpp"
#include "tool/render_plans.hpp"
#include "tool/render_top_view.hpp"

namespace ab::cli {
namespace {

struct RenderArgs {
  std::string scenario;
  int config = 0;
  int episode = 0;
  std::string output;
  std::vector<std::string> sets;
  std::vector<std::string> plugins;
  int every = 25;  // control steps between camera frames (25 x 32 ms = 0.8 s)
  std::vector<std::string> what = {"all"};
};

// Which pictures to write (--what).
struct PictureSet {
  bool camera = false;  // camera_NNNN.png
  bool top = false;     // top_view.png
  bool map = false;     // map_built_vs_true.png, frontiers.png
  bool plans = false;   // plan_NNN.png, plans_all.png
};

PictureSet pictureSet(const std::vector<std::string>& what) {
  PictureSet p;
  for (const std::string& w : what) {
    const bool all = w == "all";
    p.camera |= all || w == "camera";
    p.top |= all || w == "top";
    p.map |= all || w == "map";
    p.plans |= all || w == "plans";
  }
  return p;
}

// What the pictures are drawn from: the scenario, the episode's blocks and its trace.
struct EpisodeReplay {
  const Scenario& scenario;
  std::vector<Block> blocks;
  EpisodeTrace trace;
};

// One camera frame, 4x enlarged, its detections boxed and labelled with the block they match (or
// '?' for a false positive).
void writeCameraFrame(const CameraImage& img, const std::vector<Blob>& blobs,
                      const std::vector<BlockView>& visible, const std::filesystem::path& file) {
  std::vector<ImageDetection> dets;
  for (const Blob& b : blobs) dets.push_back({b.u_px, b.v_px});
  const FrameMatch m = matchDetections(visible, dets);
  cv::Mat rgb(img.height_px, img.width_px, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, bgr, {}, 4.0, 4.0, cv::INTER_NEAREST);  // 240 x 135 is small to look at
  for (std::size_t d = 0; d < blobs.size(); ++d) {
    std::string label = "?";
    for (const auto& [det, block] : m.hits)
      if (det == static_cast<int>(d)) label = std::to_string(block);
    const cv::Rect box(blobs[d].box.x * 4 - 2, blobs[d].box.y * 4 - 2, blobs[d].box.width * 4 + 4,
                       blobs[d].box.height * 4 + 4);
    const cv::Scalar colour = label == "?" ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 0, 255);
    cv::rectangle(bgr, box, colour, 2);
    cv::putText(bgr, label, {box.x, box.y - 4}, cv::FONT_HERSHEY_SIMPLEX, 0.6, colour, 2);
  }
  writePng(file, bgr);
}

// The camera along the true path, every `every` control steps; frames are written when `write`
// is set. Returns the block map built from the odometry pose (the top view draws it).
BlockMap replayCamera(const EpisodeReplay& r, int every, bool write,
                      const std::filesystem::path& dir) {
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
    for (const Blob& b : blobs)
      if (const auto sighting = localizer.locate(r.trace.odometry[i].pose, joints, b.u_px, b.v_px))
        map.add(*sighting);
    if (!write) continue;
    char name[64];
    std::snprintf(name, sizeof name, "camera_%04d.png", written++);
    writeCameraFrame(img, blobs, visible, dir / name);
  }
  return map;
}

std::vector<Eigen::Vector2d> positions(const std::vector<StampedPose2>& poses) {
  std::vector<Eigen::Vector2d> p;
  p.reserve(poses.size());
  for (const StampedPose2& s : poses) p.emplace_back(s.pose.x_m, s.pose.y_m);
  return p;
}

// top_view.png: everything render_top_view draws, titled with the episode and its block count.
void writeTopView(const EpisodeReplay& r, const BlockMap& map, const std::string& title,
                  const std::filesystem::path& file) {
  TopViewContent content;
  content.truth_m = positions(r.trace.truth);
  content.odometry_m = positions(r.trace.odometry);
  for (const Block& b : r.blocks) content.blocks_m.emplace_back(b.center_m[0], b.center_m[1]);
  content.collected = collectedBlocks(r.trace.events);
  for (const MappedBlock& m : map.blocks()) content.mapped_m.push_back(m.position_m.head<2>());
  content.title = title + ": " + std::to_string(content.collected.size()) + " of " +
                  std::to_string(r.blocks.size()) + " blocks collected";
  writePng(file, drawTopView(r.scenario.world, content));
}

int renderCommand(const RenderArgs& args) {
  const CommandScenario loaded = loadCommandScenario({args.scenario, args.sets, args.plugins});
  const Scenario& s = pickEpisode(loaded.set, args.config, args.episode);
  std::error_code ec;
  std::filesystem::create_directories(args.output, ec);
  if (ec || !std::filesystem::is_directory(args.output))
    throw InputError(args.output, 0, "-o", "cannot create the output directory");
  // Single-threaded here, before the first GL context: the renderer's environment.
  applyLlvmpipeSettings();
  EpisodeOutput ep = runEpisode(s, args.config, args.episode, true);
  if (ep.row.status == EpisodeStatus::Error)
    std::cerr << "aislebench: episode ended with an error: " << ep.row.message << "\n";
  const EpisodeReplay replay{s, drawEpisodeSetup(s, ep.row.seed).blocks, std::move(ep.trace)};
  const std::filesystem::path dir(args.output);
  const PictureSet what = pictureSet(args.what);
  if (what.camera || what.top) {
    const BlockMap map = replayCamera(replay, args.every, what.camera, dir);
    if (what.top)
      writeTopView(replay, map,
                   s.name + ", config " + std::to_string(args.config) + ", episode " +
                       std::to_string(args.episode),
                   dir / "top_view.png");
  }
  if (what.map) writeMapPictures(s, replay.trace, dir, std::cerr);
  if (what.plans) writePlanPictures(s, replay.trace, dir, std::cerr);
  return kExitOk;
}

}  // namespace

Command addRenderCommand(CLI::App& app, const Context&) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Write PNG pictures of one episode");
  sub->add_option("scenario", args->scenario,
                  "Scenario YAML file, or a name 'aislebench list scenarios' prints (default: the "
                  "built-in grocery store)");
  sub->add_option("--episode", args->episode, "Episode K (0-based, as in the CSV)")
      ->required()
      ->check(atLeast(0));
  sub->add_option("--config", args->config,
                  "Configuration K of the scenario's matrix (0-based, the CSV's config column)")
      ->check(atLeast(0))
      ->capture_default_str();
  sub->add_option("-o,--output", args->output, "Directory for the PNG files")->required();
  sub->add_option("--set", args->sets,
                  "Override a scenario key, e.g. --set perception.detector=hsv")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  sub->add_option("--plugin", args->plugins,
                  "Load a component plugin the run was made with (as for run); repeatable")
      ->type_name("LIB.so");
  sub->add_option("--every", args->every, "Control steps between camera frames")
      ->check(atLeast(1))
      ->capture_default_str();
  sub->add_option("--what", args->what,
                  "Pictures to write, comma-separated: camera (frames), top (top view), map "
                  "(built vs true map, frontiers), plans (each plan, all plans), all")
      ->delimiter(',')
      ->check(CLI::IsMember({"all", "camera", "top", "map", "plans"}))
      ->capture_default_str();
  return {sub, [args] { return renderCommand(*args); }};
}

}  // namespace ab::cli
