// Finding libController and the Python package; see controller_runtime.hpp.
#include "webots/host/controller_runtime.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace ab::webots {
namespace fs = std::filesystem;

ControllerLaunch withRuntime(ControllerLaunch launch) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  // Installed: PREFIX/bin/aislebench, PREFIX/LIBDIR/libController.so and the package under
  // PREFIX/LIBDIR/aislebench/python; else the build tree this binary was built in.
  std::vector<std::pair<fs::path, fs::path>> places;  // {library folder, package folder}
  if (!ec) {
    const fs::path prefix = exe.parent_path().parent_path();
    places.emplace_back(prefix / AB_INSTALL_LIBDIR,
                        prefix / AB_INSTALL_LIBDIR / "aislebench/python");
  }
  places.emplace_back(fs::path(AB_WEBOTS_BUILD_DIR) / "lib",
                      fs::path(AB_WEBOTS_BUILD_DIR) / "python");
  for (const auto& [lib, package] : places) {
    if (fs::exists(lib / "libController.so") && fs::exists(package / "controller")) {
      launch.library = (lib / "libController.so").string();
      launch.library_dir = lib.string();
      launch.python_path = package.string();
      break;
    }
  }
  if (launch.library.empty())
    throw std::runtime_error("the Webots controller library (libController.so) is not installed");
  launch.python = access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
  return launch;
}

}  // namespace ab::webots
