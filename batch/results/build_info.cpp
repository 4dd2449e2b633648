// Build facts from compile definitions (set in bench/CMakeLists.txt) and the libraries' own
// version macros and variables; see build_info.hpp.
#include "batch/results/build_info.hpp"

#include <box2d/b2_common.h>
#include <dlfcn.h>
#include <sundials/sundials_config.h>
#include <tbb/version.h>

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#if __has_include(<ompl/config.h>)
#include <ompl/config.h>
#endif
#if __has_include(<opencv2/core/version.hpp>)
#include <opencv2/core/version.hpp>
#endif

#ifndef AB_VERSION
#define AB_VERSION "unknown"
#endif
#ifndef AB_GIT_COMMIT
#define AB_GIT_COMMIT "unknown"
#endif
#ifndef AB_YAML_CPP_VERSION
#define AB_YAML_CPP_VERSION "unknown"
#endif
#ifndef AB_SCENARIO_DIR
#define AB_SCENARIO_DIR "scenarios"
#endif

namespace ab {
namespace {

std::string dotted(int a, int b, int c) {
  return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}

std::string omplVersion() {
#if defined(OMPL_MAJOR_VERSION)
  // Debian's ompl/config.h leaves OMPL_VERSION empty; the numeric parts are always set.
  return dotted(OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION);
#elif defined(AB_OMPL_VERSION)
  return AB_OMPL_VERSION;
#else
  return "unknown";
#endif
}

std::string opencvVersion() {
#if defined(CV_VERSION)
  return CV_VERSION;
#elif defined(AB_OPENCV_VERSION)
  return AB_OPENCV_VERSION;
#else
  return "unknown";
#endif
}

// The package version, plus the linked library's own b2_version when it says otherwise
// (Box2D 2.4.1 still reports 2.4.0 there).
std::string box2dVersion() {
  const std::string linked = dotted(b2_version.major, b2_version.minor, b2_version.revision);
#if defined(AB_BOX2D_VERSION)
  const std::string package = AB_BOX2D_VERSION;
  if (!package.empty() && package != linked) return package + " (b2_version " + linked + ")";
#endif
  return linked;
}

}  // namespace

BuildInfo buildInfo() {
  BuildInfo info;
  info.tool_version = AB_VERSION;
  info.git_commit = AB_GIT_COMMIT;
#if defined(__clang__)
  info.compiler = std::string("clang ") + __VERSION__;
#elif defined(__GNUC__)
  info.compiler = std::string("gcc ") + __VERSION__;
#else
  info.compiler = __VERSION__;
#endif
  info.libraries = {
      {"box2d", box2dVersion()},
      {"sundials", SUNDIALS_VERSION},
      {"ompl", omplVersion()},
      {"opencv", opencvVersion()},
      {"eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"tbb", TBB_VERSION_STRING},
      {"yaml-cpp", AB_YAML_CPP_VERSION},
      {"nlohmann_json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                               NLOHMANN_JSON_VERSION_PATCH)},
  };
  return info;
}

// The object this function is linked into (the tool, or the Python extension), found by its own
// address, so an installed copy looks under its own prefix whatever the current directory is.
// For the executable the loader may know only the name it was started by ("aislebench" from
// PATH), so the kernel's /proc/self/exe names it; a shared object has its loaded path.
std::string scenarioDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path object;
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&scenarioDir), &info) != 0 && info.dli_fname &&
      std::string_view(info.dli_fname).find(".so") != std::string_view::npos)
    object = info.dli_fname;
  else
    object = fs::read_symlink("/proc/self/exe", ec);
  fs::path dir = fs::weakly_canonical(object, ec).parent_path();
  // PREFIX/bin/aislebench or PREFIX/lib/python3/dist-packages/_aislebench*.so: a few levels up.
  for (int up = 0; up < 4 && !dir.empty() && dir != dir.root_path(); ++up, dir = dir.parent_path())
    if (const fs::path shipped = dir / "share" / "aislebench" / "scenarios";
        fs::is_directory(shipped, ec))
      return shipped.string();
  return AB_SCENARIO_DIR;
}

}  // namespace ab
