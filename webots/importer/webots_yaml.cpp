// Writing an imported world as scenario YAML; see webots_yaml.hpp. Flow-style entries, one per
// line, in the order the world file had them, so the output diffs well against grocery.yaml.
#include "webots/importer/webots_yaml.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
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

// A sensor's number as the file gave it (the shortest text that reads back the same double): a
// minimum and maximum range a micrometre apart must stay apart.
std::string exact(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : num(v);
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

// The lidar's rays the built-in body mask keeps (robot.sensors.lidar.mask_first .. mask_last):
// those within a quarter turn of straight ahead, as the reference project's [83:-83] slice of
// the Hokuyo's 667 rays over 240 degrees; every ray when the field of view is a half turn or less.
std::pair<int, int> frontRays(const WebotsLidar& l) {
  const int last_ray = l.horizontal_resolution - 1;
  const double beyond_rad = 0.5 * l.field_of_view_rad - 0.5 * std::numbers::pi;
  if (beyond_rad <= 0.0 || last_ray == 0) return {0, last_ray};
  const int first = static_cast<int>(std::lround(beyond_rad * last_ray / l.field_of_view_rad));
  return {first, last_ray - first};
}

std::string deviceLine(const std::string& type, const std::string& name, int line) {
  return type + " " + quoted(name) + (line > 0 ? " (line " + std::to_string(line) + ")" : "");
}

// Comment lines indented under robot:, broken at spaces to stay within 100 columns.
std::string note(const std::string& text) {
  constexpr std::size_t kWidth = 100 - 4;
  std::string out, line;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find(' ', at);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(at, end - at);
    if (!line.empty() && line.size() + 1 + word.size() > kWidth) {
      out += comment(line).insert(0, "  ");
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    at = end + 1;
  }
  return out + comment(line).insert(0, "  ");
}

// robot.sensors: the camera's and lidar's numbers from the robot's devices, and comments
// listing what it carries.
std::string sensors(const WebotsImport& in) {
  const WebotsRobotDevices& d = in.robot_devices;
  std::string listed;
  const auto list_device = [&listed](const std::string& text) {
    listed += (listed.empty() ? "" : ", ") + text;
  };
  if (d.camera)
    list_device(deviceLine("Camera", d.camera->name, d.camera->line) +
                (d.camera->has_recognition ? " with Recognition" : ""));
  if (d.display)
    list_device(deviceLine("Display", d.display->name, d.display->line) + " " +
                std::to_string(d.display->width_px) + " x " + std::to_string(d.display->height_px));
  if (d.lidar)
    list_device(d.lidar->from_proto_slot
                    ? deviceLine(d.lidar->type, d.lidar->name, 0) + " (the PROTO's lidarSlot)"
                    : deviceLine(d.lidar->type, d.lidar->name, d.lidar->line));
  if (d.compass) list_device(deviceLine("Compass", d.compass->name, d.compass->line));
  if (d.gps) list_device(deviceLine("GPS", d.gps->name, d.gps->line));
  std::string y =
      note("The " + in.robot_type + "'s devices: " + (listed.empty() ? "none" : listed) + ".");
  if (!d.others.empty())
    y += note("Not modelled from the file: " + std::to_string(d.others.size()) + " more devices (" +
              deviceLine(d.others[0].type, d.others[0].name, 0) +
              (d.others.size() > 1 ? ", ..." : "") + ").");
  // Only the sensors the robot has: a `sensors:` key without entries would replace the base's.
  std::string entries;
  if (const auto& l = d.lidar) {
    if (l->number_of_layers > 1)
      entries += "  " + note("Its " + std::to_string(l->number_of_layers) +
                             " layers are simulated as one plane.");
    const auto [first, last] = frontRays(*l);
    entries += "    lidar: {enabled: true, rays: " + std::to_string(l->horizontal_resolution) +
               ", fov_rad: " + exact(l->field_of_view_rad) +
               ", range_min_m: " + exact(l->min_range_m) +
               ", range_max_m: " + exact(l->max_range_m) + ",\n" +
               "            mask_first: " + std::to_string(first) +
               ", mask_last: " + std::to_string(last) + "}\n";
  } else {
    y +=
        note("No lidar on the robot: the built-in store TIAGo's stays (the mission maps with it).");
  }
  if (const auto& c = d.camera) {
    entries += "    camera: {enabled: true, width_px: " + std::to_string(c->width_px) +
               ", height_px: " + std::to_string(c->height_px) +
               ", hfov_rad: " + exact(c->field_of_view_rad) + "}\n";
  } else {
    y += note(
        "No camera on the robot: the built-in store TIAGo's head camera stays (the mission "
        "sees blocks with it).");
  }
  if (!entries.empty()) y += "  sensors:\n" + entries;
  return y;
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
  y +=
      "# Everything but the world, the robot's start and its camera's and lidar's numbers (robot,\n"
      "# sensors, noise, mission) is the built-in store's.\n";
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
  if (in.has_robot) y += sensors(in);
  return y;
}

}  // namespace ab
