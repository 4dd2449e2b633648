// `aislebench replay [SCENARIO] --episode K -o EP.mp4|EP.webm|FRAME.png`: one episode,
// re-simulated from its seed, as the report's top-down replay in a video file (OpenCV's videoio
// with Debian's FFmpeg: H.264 in .mp4, VP8 in .webm), or with --at T the single frame at
// simulated time T as a PNG; --camera-inset adds what the head camera showed the robot.
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "robot/api/input_error.hpp"
#include "tool/command_scenario.hpp"
#include "tool/commands.hpp"
#include "tool/replay_frame.hpp"

namespace ab::cli {
namespace {

struct ReplayArgs {
  std::string scenario;
  int config = 0;
  int episode = 0;
  std::string output;
  std::vector<std::string> sets;
  std::vector<std::string> plugins;
  double fps = 25.0;  // frames are 0.2 simulated s apart: 25 fps plays 5x faster than real time
  double at_s = -1.0;
  bool camera_inset = false;
};

std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// A writer for `path`: the first of the codecs this OpenCV build can open for the container.
cv::VideoWriter openWriter(const std::string& path, const cv::Size& size, double fps) {
  const std::string ext = extension(path);
  std::vector<int> codecs;
  if (ext == ".mp4")
    codecs = {cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
              cv::VideoWriter::fourcc('m', 'p', '4', 'v')};
  if (ext == ".webm") codecs = {cv::VideoWriter::fourcc('V', 'P', '8', '0')};
  for (int codec : codecs) {
    cv::VideoWriter w(path, cv::CAP_FFMPEG, codec, fps, size, true);
    if (w.isOpened()) return w;
  }
  throw InputError(path, 0, "-o", "cannot open a video writer for it (.mp4 or .webm)");
}

int replayCommand(const ReplayArgs& args) {
  const std::string ext = extension(args.output);
  if (ext != ".mp4" && ext != ".webm" && ext != ".png")
    throw InputError(args.output, 0, "-o", "the file must end in .mp4, .webm or .png");
  if (ext == ".png" && args.at_s < 0)
    throw InputError("--at", 0, "", "a .png output needs --at T (the simulated time to show)");
  const CommandScenario loaded = loadCommandScenario({args.scenario, args.sets, args.plugins});
  const Scenario& s = pickEpisode(loaded.set, args.config, args.episode);
  TraceOptions trace;
  trace.camera_frames = args.camera_inset;
  if (args.camera_inset && !s.robot.camera.enabled)
    throw InputError("--camera-inset", 0, "",
                     "the scenario's robot has no head camera (robot.sensors.camera.enabled)");
  const EpisodeOutput ep = runTracedEpisode(s, args.config, args.episode, trace);
  if (ep.row.status == EpisodeStatus::Error)
    std::cerr << "aislebench: episode ended with an error: " << ep.row.message << "\n";
  const ReplayInput in{s, ep.row, drawEpisodeSetup(s, ep.row.seed).blocks, ep.trace};
  const std::size_t frames = ep.trace.replay.frames.size();
  if (ext == ".png") {
    const cv::Mat frame = drawReplayFrame(in, replayFrameAt(ep.trace, args.at_s));
    if (!cv::imwrite(args.output, frame))
      throw InputError(args.output, 0, "-o", "cannot write the picture");
  } else {
    cv::Mat first = drawReplayFrame(in, 0);
    cv::VideoWriter writer = openWriter(args.output, first.size(), args.fps);
    writer.write(first);
    for (std::size_t i = 1; i < frames; ++i) writer.write(drawReplayFrame(in, i));
    writer.release();
  }
  std::cout << args.output << ": " << frames << " frames, " << ep.trace.events.size()
            << " events, status " << statusName(ep.row.status) << "\n";
  // Where to look: the collisions' times (events are "t_s what"), for --at.
  for (const std::string& e : ep.trace.events)
    if (e.find("collision") != std::string::npos) std::cout << "  " << e << "\n";
  return kExitOk;
}

}  // namespace

Command addReplayCommand(CLI::App& app, const Context&) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* sub = app.add_subcommand(
      "replay", "Re-simulate one episode and write its top-down replay as a video (or one frame)");
  sub->add_option("scenario", args->scenario,
                  "Scenario YAML file, or a name 'aislebench list scenarios' prints (default: the "
                  "built-in grocery store)");
  sub->add_option("--episode", args->episode, "Episode K (0-based, as in the CSV)")
      ->required()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--config", args->config, "Configuration C of the scenario's matrix")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("-o,--output", args->output, "EP.mp4, EP.webm, or FRAME.png with --at")
      ->required();
  sub->add_option("--set", args->sets, "Override a scenario key, as for run")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  sub->add_option("--plugin", args->plugins,
                  "Load a component plugin the run was made with (as for run); repeatable")
      ->type_name("LIB.so");
  sub->add_option("--fps", args->fps, "Video frames per second (one frame per 0.2 sim s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--at", args->at_s, "With a .png output: the simulated time T in seconds")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--camera-inset", args->camera_inset,
                "Show the newest head-camera frame the robot saw as an inset");
  return {sub, [args] { return replayCommand(*args); }};
}

}  // namespace ab::cli
