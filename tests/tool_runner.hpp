// Runs the built tool (AB_TOOL) with arguments through the shell and returns its exit code and
// everything it printed (stdout and stderr together, as a terminal shows them): for the tests
// of the command line's messages and exit codes.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ab::test {

struct ToolResult {
  int code = -1;
  std::string out;
};

inline ToolResult runTool(const std::string& args) {
  const std::string command = std::string(AB_TOOL) + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ToolResult r;
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
    r.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace ab::test
