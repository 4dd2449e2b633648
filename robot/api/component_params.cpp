// Component parameter look-up and checks; see component_params.hpp.
#include "robot/api/component_params.hpp"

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

ComponentParams resolveParams(const std::vector<ParamSpec>& schema, const ComponentParams& given) {
  std::vector<std::pair<std::string, double>> numbers;
  for (const auto& [n, v] : given.values()) numbers.emplace_back(n, v);
  ComponentParams out = resolveParams(schema, numbers);
  for (const ParamSpec& p : schema)
    if (p.text) out.setTexts(p.name, given.texts(p.name));
  return out;
}

std::pair<std::string, std::string> checkParams(const std::vector<ParamSpec>& schema,
                                                const ComponentParams& given) {
  const auto spec = [&schema](const std::string& name) -> const ParamSpec* {
    for (const ParamSpec& p : schema)
      if (p.name == name) return &p;
    return nullptr;
  };
  for (const auto& [name, value] : given.values())
    if (const ParamSpec* p = spec(name); p && p->text)
      return {name,
              "expected text (a string or a list of strings), got the number " + number(value)};
  for (const auto& [name, values] : given.textValues()) {
    const ParamSpec* p = spec(name);
    if (!p) return checkParams(schema, {{name, 0.0}});  // the unknown-name message
    if (!p->text) return {name, "expected a number" + (p->unit.empty() ? "" : " in " + p->unit)};
  }
  return checkParams(schema, given.values());
}

}  // namespace ab
