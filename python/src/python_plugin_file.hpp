// A `.py` plugin: the file is run (aislebench._plugin_files.load_file) and every component it
// registers goes into the registry, recorded like a shared library's (path, sha256, version,
// names) for the manifest. Used by the module and by the tool's embedded interpreter.
#pragma once

#include <string>

#include "batch/plugins/plugins.hpp"

namespace ab::python {

// Takes the GIL. Throws InputError (file = path, key "plugin") when the file cannot be run or
// registers nothing; the message carries the Python exception's last line.
LoadedPlugin loadPythonFile(const std::string& path, Components& components);

}  // namespace ab::python
