// Component parameter look-up and checks; see component_params.hpp.
#include "core/robot/component_params.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ab {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

ComponentParams resolveParams(const std::vector<ParamSpec>& schema,
                              const std::vector<std::pair<std::string, double>>& given) {
  std::vector<std::pair<std::string, double>> values;
  for (const ParamSpec& p : schema) {
    double v = p.default_value;
    for (const auto& [n, x] : given)
      if (n == p.name) v = x;
    values.emplace_back(p.name, v);
  }
  return ComponentParams(std::move(values));
}

std::pair<std::string, std::string> checkParams(
    const std::vector<ParamSpec>& schema,
    const std::vector<std::pair<std::string, double>>& given) {
  for (const auto& [name, value] : given) {
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& p : schema)
      if (p.name == name) spec = &p;
    if (!spec) {
      std::string known;
      for (const ParamSpec& p : schema) known += (known.empty() ? "" : ", ") + p.name;
      return {name, "unknown parameter '" + name + "'; this component has " +
                        (known.empty() ? std::string("no parameters") : known)};
    }
    if (!std::isfinite(value) || value < spec->min || value > spec->max)
      return {name, "must be in [" + number(spec->min) + ", " + number(spec->max) + "]" +
                        (spec->unit.empty() ? "" : " " + spec->unit) + ", got " + number(value)};
  }
  return {"", ""};
}

}  // namespace ab
