// Where the controller's side of the API is on this machine: libController and the Python
// `controller` package, installed beside the tool or in the build tree that made it.
#pragma once

#include "webots/host/controller_process.hpp"

namespace ab::webots {

// `launch` with the library, the package and the interpreter filled in for this installation
// (Debian's /usr/bin/python3 when present, else python3 from PATH). Throws std::runtime_error
// when the library cannot be found.
ControllerLaunch withRuntime(ControllerLaunch launch);

}  // namespace ab::webots
