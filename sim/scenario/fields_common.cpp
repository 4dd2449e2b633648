// Leaf field builders (numbers, ranges for per-episode draws, flags, texts) and table look-ups.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "sim/scenario/fields.hpp"

namespace ab {
namespace {

// Reads {uniform: [lo, hi]}: the draw's range, each end checked like the plain value.
std::pair<double, double> readUniform(const YAML::Node& n, const Reader& r, const std::string& key,
                                      const Check& check) {
  YAML::Node range;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    if (name != "uniform") {
      r.fail(kv.first, key + "." + name,
             "unknown key '" + name + "'; a range is {uniform: [lo, hi]}");
    }
    range.reset(kv.second);
  }
  if (!range.IsDefined()) r.fail(n, key, "a range is {uniform: [lo, hi]}");
  const Reader rr = r.child(range);
  const std::vector<double> v = rr.reals(range, key + ".uniform", check, 2);
  if (v[0] > v[1]) rr.fail(range, key + ".uniform", "range [lo, hi] needs lo <= hi");
  return {v[0], v[1]};
}

// Whether a YAML scalar is meant as a number (a text parameter's value is anything else).
bool looksNumeric(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end && *end == '\0';
}

// A string in the canonical text behind the digest: quoted, so that lists cannot alias.
std::string quotedText(const std::string& text) {
  std::string s = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

}  // namespace

Field realField(std::string key, double& ref, Check check, bool drawable) {
  Field f;
  f.key = key;
  f.type = drawable ? "number or {uniform: [lo, hi]}" : "number";
  f.check = check;
  if (drawable) f.real = &ref;
  f.read = [&ref, key, check, drawable](const YAML::Node& n, const Reader& r) {
    if (drawable && n.IsMap()) {
      const auto [lo, hi] = readUniform(n, r, key, check);
      ref = lo + 0.5 * (hi - lo);  // the nominal value is the range's midpoint
      r.addDraw({key, lo, hi});
      return;
    }
    ref = r.real(n, key, check);
  };
  f.text = [&ref] { return numberText(ref); };
  return f;
}

Field intField(std::string key, int& ref, Check check, bool drawable) {
  Field f;
  f.key = key;
  f.type = drawable ? "whole number or {uniform: [lo, hi]}" : "whole number";
  f.check = check;
  if (drawable) f.integer = &ref;
  f.read = [&ref, key, check, drawable](const YAML::Node& n, const Reader& r) {
    if (drawable && n.IsMap()) {
      const auto [lo, hi] = readUniform(n, r, key, check);
      if (std::floor(lo) != lo || std::floor(hi) != hi) {
        r.fail(n, key + ".uniform", "the range of a whole-number key needs whole-number ends");
      }
      ref = static_cast<int>(lo) + (static_cast<int>(hi) - static_cast<int>(lo)) / 2;
      r.addDraw({key, lo, hi});
      return;
    }
    ref = r.integer(n, key, check);
  };
  f.text = [&ref] { return std::to_string(ref); };
  return f;
}

Field boolField(std::string key, bool& ref) {
  Field f;
  f.key = key;
  f.type = "true | false";
  f.read = [&ref, key](const YAML::Node& n, const Reader& r) { ref = r.boolean(n, key); };
  f.text = [&ref] { return std::string(ref ? "true" : "false"); };
  return f;
}

Field seedField(std::string key, std::uint64_t& ref) {
  Field f;
  f.key = key;
  f.type = "whole number (64 bit)";
  f.read = [&ref, key](const YAML::Node& n, const Reader& r) { ref = r.unsignedInt(n, key); };
  f.text = [&ref] { return std::to_string(ref); };
  return f;
}

Field textField(std::string key, std::string& ref) {
  Field f;
  f.key = key;
  f.type = "text";
  f.read = [&ref, key](const YAML::Node& n, const Reader& r) { ref = r.text(n, key); };
  f.text = [&ref] { return ref; };
  return f;
}

Field nameField(std::string key, std::string& ref, std::vector<std::string> names) {
  Field f;
  f.key = key;
  f.type = "name";
  for (const std::string& name : names) f.choices += (f.choices.empty() ? "" : " | ") + name;
  f.read = [&ref, key, names](const YAML::Node& n, const Reader& r) {
    const std::string s = r.text(n, key);
    if (std::find(names.begin(), names.end(), s) != names.end()) {
      ref = s;
      return;
    }
    std::string allowed;
    for (const std::string& name : names) allowed += (allowed.empty() ? "" : ", ") + name;
    const std::string old = aliasesOf(key);
    r.fail(n, key,
           "unknown value '" + s + "'; allowed: " + allowed +
               (old.empty() ? std::string() : " (old spellings: " + old + ")"));
  };
  f.text = [&ref] { return ref; };
  return f;
}

Field realsField(std::string key, std::vector<double>& ref, Check check) {
  Field f;
  f.key = key;
  f.type = "list of numbers";
  f.check = check;
  f.read = [&ref, key, check](const YAML::Node& n, const Reader& r) {
    ref = r.reals(n, key, check, 0);
  };
  f.text = [&ref] {
    std::string s = "[";
    for (std::size_t i = 0; i < ref.size(); ++i) s += (i ? "," : "") + numberText(ref[i]);
    return s + "]";
  };
  return f;
}

Field componentParamsField(std::string key, ComponentParams& ref) {
  Field f;
  f.key = key;
  f.type = kComponentParamsType;
  f.read = [&ref, key](const YAML::Node& n, const Reader& r) {
    std::vector<std::pair<std::string, double>> given;
    std::vector<std::pair<std::string, std::vector<std::string>>> texts;
    if (!n.IsNull()) {
      if (!n.IsMap()) r.fail(n, key, "expected a map of parameter names to values");
      for (const auto& kv : n) {
        const std::string name = kv.first.Scalar();
        const std::string k = key + "." + name;
        const Reader vr = r.child(kv.second);
        vr.record(k, kv.first);
        const YAML::Node& v = kv.second;
        if (v.IsSequence()) {  // a list of strings (a program's arguments)
          std::vector<std::string> list;
          for (const YAML::Node& e : v) {
            if (!e.IsScalar()) vr.fail(e, k, "expected a list of strings");
            list.push_back(e.Scalar());
          }
          texts.emplace_back(name, std::move(list));
        } else if (v.IsScalar() && (v.Scalar() == "true" || v.Scalar() == "false")) {
          given.emplace_back(name, vr.boolean(v, k) ? 1.0 : 0.0);
        } else if (v.IsScalar() && (v.Tag() == "!" || !looksNumeric(v.Scalar()))) {
          // Text: a quoted scalar (yaml-cpp tags those "!") or one that is not a number.
          texts.emplace_back(name, std::vector<std::string>{v.Scalar()});
        } else {
          given.emplace_back(name, vr.real(v, k, anyValue()));
        }
      }
    }
    ref = ComponentParams(std::move(given));
    for (auto& [name, list] : texts) ref.setTexts(name, std::move(list));
  };
  f.text = [&ref] {
    std::string s = "{";
    for (const auto& [name, v] : ref.values())
      s += (s.size() > 1 ? "," : "") + name + ":" + numberText(v);
    for (const auto& [name, list] : ref.textValues()) {
      s += (s.size() > 1 ? "," : "") + name + ":[";
      for (std::size_t i = 0; i < list.size(); ++i) s += (i ? "," : "") + quotedText(list[i]);
      s += "]";
    }
    return s + "}";
  };
  return f;
}

const Field* findField(const Table& table, const std::string& key) {
  for (const Field& f : table) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

bool isGroup(const Table& table, const std::string& key) {
  for (const Field& f : table) {
    if (f.key.size() > key.size() && f.key.compare(0, key.size(), key) == 0 &&
        f.key[key.size()] == '.') {
      return true;
    }
  }
  return false;
}

std::vector<std::string> childNames(const Table& table, const std::string& prefix) {
  std::vector<std::string> names;
  const std::string head = prefix.empty() ? "" : prefix + ".";
  for (const Field& f : table) {
    if (f.key.compare(0, head.size(), head) != 0) continue;
    const std::string rest = f.key.substr(head.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

}  // namespace ab
