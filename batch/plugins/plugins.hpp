// Loading user code: shared libraries that register components (robot/api/plugin_api.hpp).
// Each load is checked (the file exists, is a library, has the entry point, speaks this ABI,
// adds no name twice) and recorded (path, sha256, self-declared version, the names it added)
// for the manifest, so that runs made with different plugin builds never pair silently.
#pragma once

#include <string>
#include <vector>

#include "robot/api/components.hpp"

namespace ab {

struct LoadedPlugin {
  std::string path;     // as given (relative paths are the caller's, resolved by it)
  std::string sha256;   // of the library file, hex
  std::string version;  // the plugin's own version text
  std::vector<std::string> components;  // "controller my_pid", ... in registration order
};

// Loads `path` and registers its components into `components`. Throws InputError (file = the
// path, key "plugin") for a missing file, a file that is not a loadable library, a library
// without the entry point, another ABI version, or a name already registered. The library stays
// loaded for the life of the process (its components' code lives there).
LoadedPlugin loadPlugin(const std::string& path, Components& components);

// The hex SHA-256 of a file's bytes (OpenSSL's EVP digest); throws InputError when unreadable.
std::string fileSha256(const std::string& path);

}  // namespace ab
