// Loading scenario files: YAML text -> overrides -> matrix expansion -> table-driven parse ->
// cross-key validation -> ScenarioSet with digest. See load.hpp.
#include "sim/scenario/load.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sim/scenario/digest.hpp"
#include "sim/scenario/fields.hpp"
#include "sim/scenario/validate.hpp"
#include "sim/scenario/value_aliases.hpp"
#include "sim/scenario/walk.hpp"

namespace ab {
namespace {

constexpr std::size_t kMaxConfigs = 100000;  // a matrix beyond this is surely a typo

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// Whether `key` names a field or a group of fields of a scenario file.
bool knownKey(const std::string& key) {
  Scenario probe;
  const Table table = scenarioFields(probe);
  if (findField(table, key) || isGroup(table, key)) return true;
  // One parameter of a component (control.params.kp, planner.smoother_params.k): its schema
  // checks the name after parsing.
  const std::size_t dot = key.rfind('.');
  if (dot == std::string::npos) return false;
  const Field* params = findField(table, key.substr(0, dot));
  return params && params->type == kComponentParamsType;
}

std::string unknownKeyMessage(const std::string& key) {
  Scenario probe;
  const Table table = scenarioFields(probe);
  std::vector<std::string> keys;
  for (const Field& f : table) keys.push_back(f.key);
  const std::string hint = nearest(key, keys);
  return "unknown key" + (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)");
}

// Sets `value` at the dotted path, creating maps on the way; registers the nodes it creates
// with `origin` (when given) so their errors name where they came from.
void setPath(YAML::Node root, const std::string& key, const YAML::Node& value, ParseState& state,
             const Origin* origin) {
  const std::vector<std::string> parts = splitKey(key);
  YAML::Node cur = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = cur[parts[i]];
    if (!next.IsMap()) {
      const YAML::Node map(YAML::NodeType::Map);
      cur[parts[i]] = map;
      if (origin) state.origins.emplace_back(map, *origin);
      next.reset(cur[parts[i]]);
    }
    cur.reset(next);  // reset, not '=': assignment would overwrite the node cur refers to
  }
  cur[parts.back()] = value;
  if (origin) state.origins.emplace_back(value, *origin);
}

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));
    if (!root.IsMap()) {
      throw InputError(source, root.Mark().line + 1, "", "a scenario file must be a map of keys");
    }
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(source, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                     "malformed YAML: " + e.msg);
  }
}

// Copies into `tree` every key of `base` that `tree` does not set, merging maps key by key
// (lists, scalars and the matrix are replaced whole); grafted subtrees keep the base's origin.
void graft(YAML::Node tree, const YAML::Node& base, const Origin& origin, ParseState& state,
           bool top) {
  for (const auto& kv : base) {
    const std::string key = kv.first.Scalar();
    if (top && key == "base") continue;
    const YAML::Node& ctree = tree;
    const YAML::Node mine = ctree[key];
    if (!mine.IsDefined()) {
      tree[key] = kv.second;
      state.origins.emplace_back(kv.second, origin);
    } else if (mine.IsMap() && kv.second.IsMap() && !(top && key == "matrix")) {
      graft(tree[key], kv.second, origin, state, false);
    }
  }
}

std::string readFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path, 0, "",
                     std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) throw InputError(path, 0, "", "cannot open the file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, 0, "", "cannot read the file");
  return text;
}

// The file's tree with its `base:` chain merged in (depth counts nested bases).
YAML::Node fileTree(const std::string& text, const std::string& source, ParseState& state,
                    int depth) {
  YAML::Node root = parseYaml(text, source);
  const YAML::Node& croot = root;
  const YAML::Node base = croot["base"];
  if (!base.IsDefined()) return root;
  const Reader r = Reader(state).child(base);
  if (!base.IsScalar() || base.Scalar().empty()) r.fail(base, "base", "expected a file path");
  if (depth >= 8) r.fail(base, "base", "base files nest too deep (a cycle?)");
  std::filesystem::path path = base.Scalar();
  const bool from_file = source.empty() || source[0] != '<';
  if (path.is_relative() && from_file) path = std::filesystem::path(source).parent_path() / path;
  // `base: builtin` is the compiled-in store (what imported Webots worlds build on).
  const bool builtin = base.Scalar() == "builtin";
  const std::string base_file = builtin ? "<built-in grocery>" : path.lexically_normal().string();
  std::string base_text;
  try {
    base_text = builtin ? std::string(builtinGroceryYaml()) : readFile(base_file);
  } catch (const InputError& e) {
    r.fail(base, "base", e.what());
  }
  const YAML::Node base_root = fileTree(base_text, base_file, state, depth + 1);
  graft(root, base_root, Origin{base_file, true}, state, true);
  return root;
}

// The file's tree with its base merged and the command-line overrides applied.
YAML::Node buildTree(const std::string& text, const LoadOptions& options, ParseState& state) {
  YAML::Node root = fileTree(text, state.file, state, 0);
  const Origin set_origin{"--set", false};
  for (const Override& given : options.overrides) {
    Override o = given;
    o.key = canonicalKey(o.key);
    if (!knownKey(o.key)) throw InputError("--set", 0, given.key, unknownKeyMessage(given.key));
    if (o.key == "base") throw InputError("--set", 0, o.key, "base can only be set in a file");
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      throw InputError("--set", 0, o.key, "malformed YAML value '" + o.value + "': " + e.msg);
    }
    setPath(root, o.key, value, state, &set_origin);
  }
  return root;
}

// Hands each library of the merged tree's `plugins:` list to options.load_plugin. A failure is
// reported at the list's entry (file, line, key plugins) with the loader's own message.
void loadPlugins(const YAML::Node& root, ParseState& state, const LoadOptions& options) {
  const YAML::Node& croot = root;
  const YAML::Node list = croot["plugins"];
  if (!list.IsDefined() || list.IsNull()) return;
  const Reader r = Reader(state).child(list);
  if (!list.IsSequence()) r.fail(list, "plugins", "expected a list of plugin library paths");
  for (const YAML::Node& item : list) {
    std::filesystem::path path = r.text(item, "plugins");
    if (!options.load_plugin) r.fail(item, "plugins", "this command does not load plugins");
    const std::string file = r.file();
    if (path.is_relative() && file != "--set" && file.rfind('<', 0) != 0)
      path = std::filesystem::path(file).parent_path() / path;
    try {
      options.load_plugin(path.lexically_normal().string());
    } catch (const InputError& e) {
      r.fail(item, "plugins", e.what());
    }
  }
}

struct MatrixEntry {
  std::string key;
  std::size_t count = 0;
};

// The matrix section's keys and value counts, checked; empty when there is no matrix.
std::vector<MatrixEntry> readMatrix(const YAML::Node& root, ParseState& state) {
  std::vector<MatrixEntry> entries;
  const YAML::Node& croot = root;
  const YAML::Node m = croot["matrix"];
  if (!m.IsDefined() || m.IsNull()) return entries;
  const Reader r = Reader(state).child(m);
  if (!m.IsMap()) r.fail(m, "matrix", "expected a map from dotted key to a list of values");
  std::size_t configs = 1;
  for (const auto& kv : m) {
    const Reader cr = r.child(kv.second);
    const std::string key = kv.first.Scalar();
    const std::string where = "matrix." + key;
    if (!kv.first.IsScalar() || key.empty())
      cr.fail(kv.first, "matrix", "a matrix key must be a dotted key");
    if (key == "matrix" || key == "base" || !knownKey(canonicalKey(key)))
      cr.fail(kv.first, where, unknownKeyMessage(key));
    for (const MatrixEntry& e : entries) {
      if (canonicalKey(e.key) == canonicalKey(key)) cr.fail(kv.first, where, "duplicate key");
    }
    if (!kv.second.IsSequence() || kv.second.size() == 0) {
      cr.fail(kv.second, where, "expected a non-empty list of values to sweep");
    }
    configs *= kv.second.size();
    if (configs > kMaxConfigs) {
      cr.fail(kv.first, where,
              "the matrix has more than " + std::to_string(kMaxConfigs) + " configurations");
    }
    entries.push_back({key, kv.second.size()});
  }
  return entries;
}

// A value as the CSV column shows it: scalars as written, lists and maps in YAML flow style.
std::string valueText(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << v;
  return out.c_str();
}

// Parses and validates configuration `index` (its matrix combination, last key fastest).
Scenario loadConfig(const std::string& text, const std::string& source, const LoadOptions& options,
                    const std::vector<MatrixEntry>& matrix, std::size_t index) {
  ParseState state;
  state.file = source;
  YAML::Node root = buildTree(text, options, state);
  Scenario s;
  const YAML::Node& croot = root;
  std::vector<std::size_t> pick(matrix.size());
  for (std::size_t i = matrix.size(); i-- > 0;) {
    pick[i] = index % matrix[i].count;
    index /= matrix[i].count;
  }
  for (std::size_t i = 0; i < matrix.size(); ++i) {
    const YAML::Node value = croot["matrix"][matrix[i].key][pick[i]];
    // The value keeps the matrix's origin (a base file or --set) wherever it is placed.
    std::optional<Origin> origin;
    for (const auto& [n, o] : state.origins) {
      if (!origin && croot["matrix"].is(n)) origin = o;
    }
    const std::string key = canonicalKey(matrix[i].key);
    setPath(root, key, value, state, origin ? &*origin : nullptr);
    // The CSV column shows the primary name, so an old spelling gives the same bytes.
    s.swept.emplace_back(key, canonicalValue(key, valueText(value)));
  }
  walkMap(root, "", scenarioFields(s), Reader(state));
  s.randomize.params = state.draws;
  if (options.seed) s.seed = *options.seed;
  if (options.episodes) s.episodes = *options.episodes;
  s.components = options.components ? options.components : &builtinComponents();
  resolveComponents(s, state);  // first: what the named mission needs is validated below
  validateScenario(s, state);
  return s;
}

}  // namespace

Override parseOverride(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) throw InputError("--set", 0, text, "expected key.path=value");
  Override o{text.substr(0, eq), text.substr(eq + 1)};
  if (o.key.empty()) throw InputError("--set", 0, "", "missing key before '=' in '" + text + "'");
  for (const std::string& part : splitKey(o.key)) {
    if (part.empty()) throw InputError("--set", 0, o.key, "empty part in dotted key");
    if (part.find_first_of(" \t[]{}:,") != std::string::npos) {
      throw InputError("--set", 0, o.key, "a key is a dotted path of plain names");
    }
  }
  return o;
}

ScenarioSet loadScenarioText(const std::string& yaml_text, const std::string& source_name,
                             const LoadOptions& options) {
  if (options.episodes && *options.episodes < 1) {
    throw InputError("-n", 0, "episodes", "the number of episodes must be at least 1");
  }
  ScenarioSet set;
  set.source = source_name;
  try {
    ParseState probe;
    probe.file = source_name;
    const YAML::Node root = buildTree(yaml_text, options, probe);
    loadPlugins(root, probe, options);
    const std::vector<MatrixEntry> matrix = readMatrix(root, probe);
    std::size_t configs = 1;
    for (const MatrixEntry& e : matrix) {
      configs *= e.count;
      set.swept_keys.push_back(e.key);
    }
    for (std::size_t i = 0; i < configs; ++i) {
      set.configs.push_back(loadConfig(yaml_text, source_name, options, matrix, i));
    }
  } catch (const YAML::Exception& e) {
    // yaml-cpp should not throw once the text parsed; if it does, still report it as input.
    throw InputError(source_name, e.mark.is_null() ? 0 : e.mark.line + 1, "", e.msg);
  }
  set.digest = scenarioDigest(set.configs);
  return set;
}

ScenarioSet loadScenario(const std::string& path, const LoadOptions& options) {
  if (path.empty())
    return loadScenarioText(std::string(builtinGroceryYaml()), "<built-in grocery>", options);
  const std::string file = renamedScenarioPath(path);  // an old shipped name still loads
  return loadScenarioText(readFile(file), file, options);
}

}  // namespace ab
