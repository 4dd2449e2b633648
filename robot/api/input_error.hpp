// The one error type for bad user input (scenario files, --set overrides, command lines, CSVs):
// it names where the problem is so the tool can print file:line: key: message and exit 2.
#pragma once

#include <stdexcept>
#include <string>

namespace ab {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 when the input has no lines (a command-line flag).
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(format(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
    // Appended piece by piece: one a + b + c chain trips GCC 12's false -Wrestrict warning.
    std::string s = file;
    if (line > 0) {
      s += ':';
      s += std::to_string(line);
    }
    if (!key.empty()) {
      s += ": ";
      s += key;
    }
    s += ": ";
    s += message;
    return s;
  }
  std::string file_;
  int line_;
  std::string key_;
};

}  // namespace ab
