// Option checks of the command line whose messages read as a sentence ("must be ≥ 1, got 0")
// rather than CLI11's numeric ranges, which print the limits of a double.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <string>

namespace ab::cli {

// A whole number not below `min`.
inline CLI::Validator atLeast(long min) {
  const std::string limit = "≥ " + std::to_string(min);
  return CLI::Validator(
      [min, limit](std::string& text) -> std::string {
        long value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size())
          return "must be a whole number " + limit + ", got '" + text + "'";
        if (value < min) return "must be " + limit + ", got " + text;
        return {};
      },
      // The help's type column counts bytes, so it gets ASCII: INT:POSITIVE, INT:NONNEGATIVE.
      min == 1   ? "POSITIVE"
      : min == 0 ? "NONNEGATIVE"
                 : ">=" + std::to_string(min));
}

}  // namespace ab::cli
