// The table-driven YAML walker; see walk.hpp.
#include "sim/scenario/walk.hpp"

#include <algorithm>
#include <vector>

#include "sim/scenario/value_aliases.hpp"

namespace ab {
namespace {

std::string join(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

// Walks one map level; collects the keys read (full paths) into `seen`.
void walk(const YAML::Node& node, const std::string& prefix, const Table& table, const Reader& r,
          std::vector<std::string>& seen) {
  if (node.IsNull()) return;
  if (!node.IsMap()) {
    r.fail(node, prefix,
           prefix.empty() ? "a scenario file must be a map of keys"
                          : "expected a map of keys under '" + prefix + "'");
  }
  std::vector<std::string> here;
  for (const auto& kv : node) {
    const Reader cr = r.child(kv.second);
    if (!kv.first.IsScalar()) cr.fail(kv.first, prefix, "a key must be a plain name");
    const std::string name = kv.first.Scalar();
    const std::string key = canonicalKey(join(prefix, name));
    if (std::find(here.begin(), here.end(), name) != here.end()) {
      cr.fail(kv.first, key, "duplicate key");
    }
    here.push_back(name);
    if (const Field* f = findField(table, key)) {
      cr.record(key, cr.line(kv.second) > 0 ? kv.second : kv.first);
      f->read(kv.second, cr);
      seen.push_back(key);
    } else if (isGroup(table, key)) {
      walk(kv.second, key, table, cr, seen);
    } else {
      std::string message = "unknown key '" + name + "'";
      const std::string hint = nearest(name, childNames(table, prefix));
      if (!hint.empty()) message += " (did you mean '" + hint + "'?)";
      cr.fail(kv.first, key, message);
    }
  }
}

}  // namespace

void walkMap(const YAML::Node& node, const std::string& prefix, const Table& table,
             const Reader& r) {
  std::vector<std::string> seen;
  walk(node, prefix, table, r, seen);
}

void readObject(const YAML::Node& node, const std::string& prefix, const Table& table,
                const Reader& r) {
  if (!node.IsMap()) r.fail(node, prefix, "expected a map of keys for this entry");
  std::vector<std::string> seen;
  walk(node, prefix, table, r, seen);
  for (const Field& f : table) {
    if (f.required && std::find(seen.begin(), seen.end(), f.key) == seen.end()) {
      r.fail(node, f.key, "missing required key '" + f.key.substr(prefix.size() + 1) + "'");
    }
  }
}

std::string tableText(const Table& table) {
  std::string s;
  for (const Field& f : table) s += f.key + "=" + f.text() + "\n";
  return s;
}

}  // namespace ab
