// A fault-injection test plugin: the robot program "chaos" is the built-in stack (so its rows are
// the built-in's bytes) except on the episodes its parameters choose, where after `after_steps`
// control steps it segfaults, aborts, throws, commands a non-finite wheel speed, loops forever,
// allocates without bound or exits. An episode is chosen by its seed as the CSV prints it: the
// parameter <fault>_seed holds the seed's low 32 bits (a parameter is a double, exact there).
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/api/plugin_api.hpp"

namespace {

const char* const kFaults[] = {"segfault", "abort", "throw", "nan", "loop", "alloc", "exit"};

class Chaos final : public ab::RobotProgram {
 public:
  explicit Chaos(const ab::ProgramContext& k)
      : settings_(k.params.settingsOnly()),
        inner_(k.components.programs.make(
            "robot program", "builtin_stack",
            {k.knowledge, settings_, k.components, k.random, k.keep_trace, k.log_dir,
             k.episode_label})),
        after_steps_(static_cast<long>(k.params.get("after_steps"))) {
    const double low = static_cast<double>(k.random.episodeSeed() & 0xffffffffu);
    for (const char* fault : kFaults)
      if (k.params.get(std::string(fault) + "_seed") == low) fault_ = fault;
  }

  void begin(ab::SensorPort& sensors, const ab::RunStart& run) override {
    inner_->begin(sensors, run);
  }
  void step(ab::SensorPort& sensors, ab::CommandSink& commands) override {
    inner_->step(sensors, commands);
    if (fault_.empty() || ++steps_ < after_steps_) return;
    if (fault_ == "segfault") {
      // Both volatile: the compiler can neither see that the pointer is null nor drop the store.
      volatile int* volatile target = nullptr;
      *target = 1;
    } else if (fault_ == "abort") {
      std::abort();
    } else if (fault_ == "throw") {
      throw std::runtime_error("injected exception");
    } else if (fault_ == "nan") {
      commands.setWheels({std::nan(""), 1.0});
    } else if (fault_ == "loop") {
      volatile std::uint64_t spin = 0;
      for (;;) spin = spin + 1;  // volatile: the loop is not optimised away
    } else if (fault_ == "alloc") {
      for (;;) leak_.push_back(new char[64u << 20]);  // address space, not touched pages
    } else if (fault_ == "exit") {
      std::exit(7);
    }
  }
  bool finished() const override { return inner_->finished(); }
  void report(ab::StepReport& out) const override { inner_->report(out); }
  void reportBeliefs(ab::BeliefReport& out) const override { inner_->reportBeliefs(out); }
  std::string failure() const override { return inner_->failure(); }

 private:
  // The built-in stack's parameters: no numbers of its own, the settings the episode gave this
  // program (the scenario's tuning of the stack).
  ab::ComponentParams settings_;
  std::unique_ptr<ab::RobotProgram> inner_;
  long after_steps_;
  long steps_ = 0;
  std::string fault_;
  std::vector<char*> leak_;
};

std::vector<ab::ParamSpec> params() {
  std::vector<ab::ParamSpec> specs{
      {"after_steps", "", 200, 1, 1e9, "control steps of the chosen episode before its fault"}};
  for (const char* fault : kFaults)
    specs.push_back({std::string(fault) + "_seed", "", -1, -1, 4294967295.0,
                     std::string("the low 32 bits of the seed of the episode that faults by ") +
                         fault + " (-1: none)"});
  return specs;
}

}  // namespace

AISLEBENCH_PLUGIN("chaos 1", [](ab::PluginRegistrar& r) {
  r.addProgram({"chaos", "the built-in stack with faults injected on chosen episodes (test)",
                params(), [](const ab::ProgramContext& k) { return std::make_unique<Chaos>(k); }});
})
