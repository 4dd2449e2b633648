// abwb_fake_episode: runs one controller on the test-only fake episode (webots_fake_episode.hpp)
// and prints what came back as JSON, for tests/python/test_webots_controller.py.
// Usage: abwb_fake_episode [--steps N] [--custom-data TEXT] -- CONTROLLER [ARGS...]
// The controller inherits AISLEBENCH_WEBOTS_LIBRARY and PYTHONPATH from the caller.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/webots/webots_fake_episode.hpp"

int main(int argc, char** argv) {
  abwb_test::FakeOptions options;
  std::vector<std::string> controller;
  int i = 1;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--steps" && i + 1 < argc) {
      options.steps = std::atoi(argv[++i]);
    } else if (a == "--custom-data" && i + 1 < argc) {
      options.custom_data = argv[++i];
    } else if (a == "--") {
      ++i;
      break;
    } else {
      std::cerr << "abwb_fake_episode: unknown argument " << a << "\n";
      return 2;
    }
  }
  for (; i < argc; ++i) controller.emplace_back(argv[i]);
  if (controller.empty()) {
    std::cerr << "usage: abwb_fake_episode [--steps N] [--custom-data TEXT] -- CONTROLLER...\n";
    return 2;
  }
  const abwb_test::FakeRun r = abwb_test::run_fake_episode(controller, options);
  nlohmann::json out;
  out["exit_code"] = r.exit_code;
  out["signal"] = r.signal;
  out["timed_out"] = r.timed_out;
  out["steps_served"] = r.steps_served;
  out["step_ms"] = r.step_ms;
  out["fail_message"] = r.fail_message;
  out["output"] = r.output;
  out["custom_data"] = r.custom_data;
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& commands : r.commands) {
    nlohmann::json step = nlohmann::json::object();
    for (size_t d = 0; d < commands.size(); ++d) {
      const abwb_command& c = commands[d];
      // inf is not JSON: targets are strings ("inf", "-inf") when infinite.
      nlohmann::json target = c.target_position;
      if (std::isinf(c.target_position)) target = c.target_position > 0 ? "inf" : "-inf";
      step[r.device_names[d]] = {{"period", c.sampling_period_ms},
                                 {"recognition_period", c.recognition_period_ms},
                                 {"target", target},
                                 {"velocity", c.velocity},
                                 {"acceleration", c.acceleration}};
    }
    steps.push_back(step);
  }
  out["commands"] = steps;
  nlohmann::json pixels = nlohmann::json::array();  // the display's drawn pixels
  for (int y = 0; y < r.display_height; ++y) {
    for (int x = 0; x < r.display_width; ++x) {
      const auto p = r.display_pixel(x, y);
      if (p[0] || p[1] || p[2] || p[3]) pixels.push_back({x, y, p[0], p[1], p[2], p[3]});
    }
  }
  out["display_pixels"] = pixels;
  std::cout << out.dump() << "\n";
  return 0;
}
