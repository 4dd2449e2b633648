// A component's own parameters: the schema it declares (name, unit, default, range, meaning)
// and the values a scenario gives it (`control.params: {kp: 2.0}`), checked against that schema
// when the scenario is loaded, so a typo is a file:line: key error before any episode runs.
// Beside them, typed settings: what a built-in part is tuned with when that is more than numbers
// and texts (the built-in stack hands its controller the control section this way).
#pragma once

#include <any>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ab {

// One parameter of a component. Values are numbers (a flag is 0 or 1 with range [0, 1]) or, for
// a parameter declared `text`, a list of strings (a path, a program's arguments; a YAML scalar
// is a list of one).
struct ParamSpec {
  std::string name;  // e.g. "kp"; the scenario key is <section>.params.<name>
  std::string unit;  // e.g. "1/s", "m", "" for a pure number
  double default_value = 0.0;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::string meaning;
  bool text = false;  // a list of strings; default_value, min and max do not apply
  bool path = false;  // a text that names a file: relative to the scenario file that gives it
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

  // A text parameter's strings (empty when not given); `text` is the first or "".
  const std::vector<std::string>& texts(std::string_view name) const {
    for (const auto& [n, v] : texts_)
      if (n == name) return v;
    static const std::vector<std::string> none;
    return none;
  }
  std::string text(std::string_view name) const {
    const std::vector<std::string>& v = texts(name);
    return v.empty() ? std::string() : v.front();
  }
  const std::vector<std::pair<std::string, std::vector<std::string>>>& textValues() const {
    return texts_;
  }
  void setTexts(std::string name, std::vector<std::string> values) {
    for (auto& [n, v] : texts_)
      if (n == name) {
        v = std::move(values);
        return;
      }
    texts_.emplace_back(std::move(name), std::move(values));
  }

  // Typed settings, at most one of each type: the ones of type T, or nullptr when none were
  // given. Not part of the schema nor of the scenario's digest: whoever makes the part sets them
  // (the episode gives every program the built-in stack's StackSettings; the stack gives each
  // part it makes its section). They are shared, immutable, so copying the parameters copies a
  // pointer; the type is matched as std::any matches it (by the type's name across shared
  // libraries), and a part that reads settings it was not given gets nullptr, never another type.
  template <class T>
  const T* settings() const {
    for (const std::any& s : settings_)
      if (const auto* p = std::any_cast<std::shared_ptr<const T>>(&s)) return p->get();
    return nullptr;
  }
  template <class T>
  std::shared_ptr<const T> sharedSettings() const {
    for (const std::any& s : settings_)
      if (const auto* p = std::any_cast<std::shared_ptr<const T>>(&s)) return *p;
    return nullptr;
  }
  // The settings of type T, or T's defaults when none were given: a built-in part made by a
  // program that reuses it by name without its section is tuned as the scenario defaults say.
  template <class T>
  const T& settingsOrDefaults() const {
    if (const T* s = settings<T>()) return *s;
    static const T defaults{};
    return defaults;
  }
  template <class T>
  void setSettings(T value) {
    shareSettings(std::make_shared<const T>(std::move(value)));
  }
  // Shares `value` (not copied; it must stay unchanged while any copy of these parameters lives).
  template <class T>
  void shareSettings(std::shared_ptr<const T> value) {
    for (std::any& s : settings_)
      if (std::any_cast<std::shared_ptr<const T>>(&s)) {
        s = std::move(value);
        return;
      }
    settings_.emplace_back(std::move(value));
  }
  // Only the settings, without the numbers and texts: what a program that makes a built-in part
  // by name hands on to it.
  ComponentParams settingsOnly() const {
    ComponentParams out;
    out.settings_ = settings_;
    return out;
  }

 private:
  std::vector<std::pair<std::string, double>> values_;
  std::vector<std::pair<std::string, std::vector<std::string>>> texts_;
  std::vector<std::any> settings_;  // each a std::shared_ptr<const T>
};

// The values a scenario wrote, each with the key it was written under (for errors), resolved
// against `schema`: defaults for what was not written. The caller reports unknown names and
// out-of-range values (see checkParams).
ComponentParams resolveParams(const std::vector<ParamSpec>& schema,
                              const std::vector<std::pair<std::string, double>>& given);
// The same with text parameters: numbers and texts as given, each checked against its kind.
ComponentParams resolveParams(const std::vector<ParamSpec>& schema, const ComponentParams& given);

// The first problem of `given` against `schema` as {name, message}, or {"", ""} when none:
// an unknown name (the message lists the known ones) or a value outside its range.
std::pair<std::string, std::string> checkParams(
    const std::vector<ParamSpec>& schema, const std::vector<std::pair<std::string, double>>& given);
// The same with text parameters: a number given for a text parameter or a text for a number
// is a problem too.
std::pair<std::string, std::string> checkParams(const std::vector<ParamSpec>& schema,
                                                const ComponentParams& given);

// The parameters a built-in part is made with: its own (`own`, <section>.params) and its
// section as settings.
template <class Section>
ComponentParams partParams(const ComponentParams& own, const Section& section) {
  ComponentParams p = own;
  p.setSettings(section);
  return p;
}

}  // namespace ab
