// Whole-file reads and atomic writes for the tool's outputs: a file is written to PATH.tmp and
// renamed, so a reader (or a crash half-way) never sees a torn result file.
#pragma once

#include <string>
#include <string_view>

namespace ab {

// Reads a file as bytes; throws InputError(path, 0, "", "cannot read ...") when it cannot.
std::string readTextFile(const std::string& path);

// Writes `content` to path + ".tmp", then renames it over `path`. Throws InputError naming the
// path when the directory is missing or not writable (bad -o is bad input, exit 2).
void writeFileAtomically(const std::string& path, std::string_view content);

}  // namespace ab
