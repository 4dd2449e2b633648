// The labelling wrappers, one per kind of component; see labelled_components.hpp. Each holds
// the user's object and its label, and sets the label around every call it forwards (and
// around the user's constructor and destructor).
#include "batch/plugins/labelled_components.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>

#include "webots/host/webots_component.hpp"

namespace ab {
namespace {

template <class Base>
class Labelled : public Base {
 public:
  Labelled(std::unique_ptr<Base> inner, std::shared_ptr<const std::string> label,
           Breadcrumbs& crumbs)
      : inner_(std::move(inner)), label_(std::move(label)), crumbs_(&crumbs) {}
  ~Labelled() override {
    const CrumbScope scope(crumbs_, label_.get());
    inner_.reset();
  }

 protected:
  CrumbScope scope() const { return CrumbScope(crumbs_, label_.get()); }

  std::unique_ptr<Base> inner_;

 private:
  std::shared_ptr<const std::string> label_;
  Breadcrumbs* crumbs_;
};

class LabelledController final : public Labelled<Controller> {
 public:
  using Labelled::Labelled;
  WheelCommand step(const ControlInput& in) override {
    const auto s = scope();
    return inner_->step(in);
  }
  void beginSegment() override {
    const auto s = scope();
    inner_->beginSegment();
  }
};

class LabelledProgram final : public Labelled<RobotProgram> {
 public:
  using Labelled::Labelled;
  void begin(SensorPort& sensors, const RunStart& run) override {
    const auto s = scope();
    inner_->begin(sensors, run);
  }
  void step(SensorPort& sensors, CommandSink& commands) override {
    const auto s = scope();
    inner_->step(sensors, commands);
  }
  bool finished() const override {
    const auto s = scope();
    return inner_->finished();
  }
  void report(StepReport& out) const override {
    const auto s = scope();
    inner_->report(out);
  }
  void reportBeliefs(BeliefReport& out) const override {
    const auto s = scope();
    inner_->reportBeliefs(out);
  }
  std::string failure() const override {
    const auto s = scope();
    return inner_->failure();
  }
};

class LabelledPlanner final : public Labelled<Planner> {
 public:
  using Labelled::Labelled;
  PlanAttempt plan(const PlanQuery& query) override {
    const auto s = scope();
    return inner_->plan(query);
  }
};

class LabelledLocalizer final : public Labelled<Localizer> {
 public:
  using Labelled::Labelled;
  void update(const LocalizerInput& in) override {
    const auto s = scope();
    inner_->update(in);
  }
  Pose2 pose() const override {
    const auto s = scope();
    return inner_->pose();
  }
  bool correctsOdometry() const override {
    const auto s = scope();
    return inner_->correctsOdometry();
  }
  bool usesBuiltMap() const override {
    const auto s = scope();
    return inner_->usesBuiltMap();
  }
};

class LabelledDetector final : public Labelled<BlockDetector> {
 public:
  using Labelled::Labelled;
  std::vector<Blob> detect(const CameraImage& frame) override {
    const auto s = scope();
    return inner_->detect(frame);
  }
};

class LabelledMission final : public Labelled<Mission> {
 public:
  using Labelled::Labelled;
  MissionProtocol protocol() const override {
    const auto s = scope();
    return inner_->protocol();
  }
  std::vector<RoutePoint> route(const RunStart& run) const override {
    const auto s = scope();
    return inner_->route(run);
  }
  std::string runLabel(const RunStart& run) const override {
    const auto s = scope();
    return inner_->runLabel(run);
  }
};

// For a built-in entry (by name) that runs user code: the label of what the one made from
// `context` runs; "" for an entry that runs only aislebench's code.
template <class Context>
using UserCodeLabel = std::function<std::string(const std::string& name, const Context&)>;

// The label a made component shares with its wrapper (which may outlive the factory's call).
template <class Made, class Context, class Wrapper>
std::unique_ptr<Made> makeLabelled(const std::function<std::unique_ptr<Made>(const Context&)>& make,
                                   const Context& context, std::shared_ptr<const std::string> label,
                                   Breadcrumbs& crumbs) {
  std::unique_ptr<Made> made;
  {
    const CrumbScope scope(&crumbs, label.get());
    made = make(context);
  }
  if (!made) return made;
  return std::unique_ptr<Made>(std::make_unique<Wrapper>(std::move(made), label, crumbs));
}

template <class Wrapper, class Made, class Context>
void wrapTable(ComponentTable<Made, Context>& table, const char* kind, Breadcrumbs& crumbs,
               const std::type_identity_t<UserCodeLabel<Context>>& built_in_user_code = {}) {
  // The table has no way to replace an entry, so it is rebuilt with the wrapped factories, in
  // the same order (listings and error messages stay the same).
  std::vector<ComponentEntry<Made, Context>> entries = table.entries();
  table = ComponentTable<Made, Context>();
  for (ComponentEntry<Made, Context>& e : entries) {
    if (e.origin == "built-in" && built_in_user_code) {
      e.make = [make = std::move(e.make), name = e.name, built_in_user_code,
                &crumbs](const Context& context) {
        const std::string label = built_in_user_code(name, context);
        if (label.empty()) return make(context);
        return makeLabelled<Made, Context, Wrapper>(
            make, context, std::make_shared<const std::string>(label), crumbs);
      };
    } else if (e.origin != "built-in") {
      auto label = std::make_shared<const std::string>(componentLabel(kind, e.name, e.origin));
      e.make = [make = std::move(e.make), label, &crumbs](const Context& context) {
        return makeLabelled<Made, Context, Wrapper>(make, context, label, crumbs);
      };
    }
    table.add(std::move(e));
  }
}

}  // namespace

std::string componentLabel(const std::string& kind, const std::string& name,
                           const std::string& origin) {
  const bool python = std::filesystem::path(origin).extension() == ".py";
  return (python ? "Python " : "") + kind + " '" + name + "'";
}

void labelUserComponents(Components& c, Breadcrumbs& crumbs) {
  wrapTable<LabelledMission>(c.missions, "mission", crumbs);
  // The Webots program is built in, but what it runs is the user's controller.
  wrapTable<LabelledProgram>(
      c.programs, "robot program", crumbs,
      [](const std::string& name, const ProgramContext& context) {
        return name == webots::kWebotsProgramName
                   ? webots::webotsControllerLabel(context.params)
                   : std::string();
      });
  wrapTable<LabelledController>(c.controllers, "controller", crumbs);
  wrapTable<LabelledPlanner>(c.planners, "planner", crumbs);
  wrapTable<LabelledLocalizer>(c.localizers, "localizer", crumbs);
  wrapTable<LabelledDetector>(c.detectors, "block detector", crumbs);
}

}  // namespace ab
