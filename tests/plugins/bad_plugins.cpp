// Test plugins that the loader must refuse or isolate, one per compile definition:
// AB_BAD_ABI (another ABI version), AB_DUPLICATE (takes the built-in name "bearing"),
// AB_NOT_A_PLUGIN (a library without the entry point), AB_THROWING (a controller that throws
// after 5 s of simulated driving), AB_NAN (one that returns a non-finite command), AB_RANDOM
// (one that adds device entropy to its command: what --check-determinism must catch).
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "robot/api/plugin_api.hpp"

#if defined(AB_BAD_ABI)
extern "C" int aislebench_plugin_abi() { return AISLEBENCH_PLUGIN_ABI + 99; }
extern "C" const char* aislebench_plugin_version() { return "future 9"; }
extern "C" void aislebench_plugin_register(ab::PluginRegistrar&) {}
#elif defined(AB_NOT_A_PLUGIN)
extern "C" int some_other_library_function() { return 42; }
#else
namespace {
class Faulty final : public ab::Controller {
 public:
  ab::WheelCommand step(const ab::ControlInput& in) override {
    t_s_ += in.dt_s;
#if defined(AB_THROWING)
    if (t_s_ > 5.0) throw std::runtime_error("the test controller gave up");
#elif defined(AB_NAN)
    if (t_s_ > 5.0) return {std::nan(""), 1.0};
#elif defined(AB_RANDOM)
    std::random_device entropy;
    return {2.0 + 1e-3 * (entropy() % 100), 2.0};
#endif
    return {2.0, 2.0};
  }

 private:
  double t_s_ = 0.0;
};
#if defined(AB_DUPLICATE)
constexpr const char* kName = "bearing";
#elif defined(AB_THROWING)
constexpr const char* kName = "throwing";
#elif defined(AB_RANDOM)
constexpr const char* kName = "random_controller";
#else
constexpr const char* kName = "nan_controller";
#endif
}  // namespace

AISLEBENCH_PLUGIN("faulty 1", [](ab::PluginRegistrar& r) {
  r.addController({kName, "a faulty test controller", {}, [](const ab::ControllerContext&) {
                     return std::make_unique<Faulty>();
                   }});
})
#endif
