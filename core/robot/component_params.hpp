// A component's own parameters: the schema it declares (name, unit, default, range, meaning)
// and the values a scenario gives it (`control.params: {kp: 2.0}`), checked against that schema
// when the scenario is loaded, so a typo is a file:line: key error before any episode runs.
#pragma once

#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ab {

// One parameter of a component. Values are numbers; a flag is 0 or 1 with range [0, 1].
struct ParamSpec {
  std::string name;  // e.g. "kp"; the scenario key is <section>.params.<name>
  std::string unit;  // e.g. "1/s", "m", "" for a pure number
  double default_value = 0.0;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::string meaning;
};

// The values of a component's parameters after loading: every parameter of its schema, the
// scenario's value or the default.
class ComponentParams {
 public:
  ComponentParams() = default;
  explicit ComponentParams(std::vector<std::pair<std::string, double>> values)
      : values_(std::move(values)) {}

  // The value of `name`; throws std::out_of_range when the schema has no such parameter.
  // Inline, as everything a plugin calls: a plugin needs the headers only.
  double get(std::string_view name) const {
    for (const auto& [n, v] : values_)
      if (n == name) return v;
    throw std::out_of_range("no component parameter '" + std::string(name) + "'");
  }
  const std::vector<std::pair<std::string, double>>& values() const { return values_; }

 private:
  std::vector<std::pair<std::string, double>> values_;
};

// The values a scenario wrote, each with the key it was written under (for errors), resolved
// against `schema`: defaults for what was not written. The caller reports unknown names and
// out-of-range values (see checkParams).
ComponentParams resolveParams(const std::vector<ParamSpec>& schema,
                              const std::vector<std::pair<std::string, double>>& given);

// The first problem of `given` against `schema` as {name, message}, or {"", ""} when none:
// an unknown name (the message lists the known ones) or a value outside its range.
std::pair<std::string, std::string> checkParams(
    const std::vector<ParamSpec>& schema, const std::vector<std::pair<std::string, double>>& given);

}  // namespace ab
