// Writing an imported world as scenario YAML; see webots_yaml.hpp. Flow-style entries, one per
// line, in the order the world file had them, so the output diffs well against grocery.yaml.
#include "core/scenario/webots_yaml.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

namespace ab {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  // Below a micrometre the fixed format would print 0 (and a tiny size would read as 0).
  if (v != 0.0 && std::abs(v) < 1e-6) std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of("eE") != std::string::npos) return s;
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

template <class Array>
std::string list(const Array& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + num(values[i]);
  return s + "]";
}

// A YAML double-quoted scalar: names come from the world file and may hold anything.
std::string quoted(const std::string& text) {
  std::string s = "\"";
  for (const unsigned char c : text) {
    if (c == '"' || c == '\\') {
      s += '\\';
      s += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      s += buf;
    } else {
      s += static_cast<char>(c);
    }
  }
  return s + "\"";
}

// A comment line: no line breaks may escape into the YAML.
std::string comment(const std::string& text) {
  std::string s = "# ";
  for (const char c : text) s += (c == '\n' || c == '\r') ? ' ' : c;
  return s + "\n";
}

// A world list: "key: []" when empty, else one flow-style entry per line.
std::string section(const std::string& key, const std::vector<std::string>& entries) {
  if (entries.empty()) return "  " + key + ": []\n";
  std::string s = "  " + key + ":\n";
  for (const std::string& e : entries) s += "    - " + e + "\n";
  return s;
}

std::string boxes(const std::string& key, const std::vector<BoxObstacle>& list_in) {
  std::vector<std::string> entries;
  for (const BoxObstacle& b : list_in)
    entries.push_back("{name: " + quoted(b.name) + ", center_m: " + list(b.center_m) +
                      ", size_m: " + list(b.size_m) + ", yaw_rad: " + num(b.yaw_rad) +
                      ", height_m: " + num(b.height_m) + "}");
  return section(key, entries);
}

}  // namespace

std::string webotsScenarioYaml(const WebotsImport& in, const std::string& world_name,
                               const std::string& source) {
  const World& w = in.world;
  std::string y = comment("Imported by `aislebench import-webots` from " + source + " (" +
                          in.header + "): " + std::to_string(in.nodes) + " nodes, " +
                          std::to_string(in.externprotos) + " EXTERNPROTO lines.");
  if (in.skipped.empty()) {
    y += "# Every node type was understood.\n";
  } else {
    std::string skipped;
    int total = 0;
    for (const auto& [type, count] : in.skipped) {
      skipped += (skipped.empty() ? "" : ", ") + type + " x" + std::to_string(count);
      total += count;
    }
    y += comment("Skipped " + std::to_string(total) + " nodes, by type: " + skipped + ".");
  }
  if (!in.unreachable.empty()) {
    y += comment(std::to_string(in.unreachable.size()) +
                 " target blocks are unreachable and left out of world.blocks (blocks_total):");
    for (const UnreachableBlock& u : in.unreachable)
      y += comment("  " + list(u.block.center_m) + ": " + u.reason);
  }
  y += "# Everything but the world (robot, sensors, noise, mission) is the built-in store's.\n";
  y += "base: builtin\nname: " + quoted(world_name) + "\n\nworld:\n";
  y +=
      "  floor: {size_m: " + list(w.floor_size_m) + ", center_m: " + list(w.floor_center_m) + "}\n";
  y += boxes("walls", w.walls);
  std::vector<std::string> lines;
  for (const ShelfUnit& u : w.shelves)
    lines.push_back("{name: " + quoted(u.name) + ", center_m: " + list(u.center_m) +
                    ", size_m: " + list(u.size_m) + ", yaw_rad: " + num(u.yaw_rad) +
                    ", front_yaw_rad: " + num(u.front_yaw_rad) + ", height_m: " + num(u.height_m) +
                    ", board_heights_m: " + list(u.board_heights_m) + "}");
  y += section("shelves", lines);
  y += boxes("tables", w.tables);
  lines.clear();
  for (const Block& b : w.blocks)
    lines.push_back("{center_m: " + list(b.center_m) + ", size_m: " + num(b.size_m) + "}");
  y += section("blocks", lines);
  lines.clear();
  for (const Item& it : w.items)
    lines.push_back("{kind: " + quoted(it.kind) + ", center_m: " + list(it.center_m) +
                    ", size_m: " + list(it.size_m) + ", color_rgb: " + list(it.color_rgb) + "}");
  y += section("items", lines);
  y += "\n" + (in.has_robot ? comment("The " + in.robot_type + "'s pose in the world file.")
                            : "# The world file has no robot: the start is the floor's centre.\n");
  y += "robot:\n  start: {x_m: " + num(in.robot_start.x_m) + ", y_m: " + num(in.robot_start.y_m) +
       ", yaw_rad: " + num(in.robot_start.yaw_rad) + "}\n";
  return y;
}

}  // namespace ab
