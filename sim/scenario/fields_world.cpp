// The world: section of the schema: floor, and the lists of walls, shelves, tables, blocks and
// items, each entry an object with its own small table of keys.
#include "sim/scenario/fields.hpp"
#include "sim/scenario/walk.hpp"

namespace ab {
namespace {

Field required(Field f) {
  f.required = true;
  return f;
}

// A list of objects of type T, each read with `entry(element, "key[i]")`.
template <class T, class EntryTable>
Field listField(std::string key, std::vector<T>& ref, EntryTable entry) {
  Field f;
  f.key = key;
  f.type = "list of entries (" + key + "[].*)";
  f.read = [&ref, key, entry](const YAML::Node& n, const Reader& r) {
    ref.clear();
    if (n.IsNull()) return;  // `walls:` with nothing = no walls
    if (!n.IsSequence()) r.fail(n, key, "expected a list of entries");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const YAML::Node e = n[i];
      const std::string prefix = key + "[" + std::to_string(i) + "]";
      T element;
      readObject(e, prefix, entry(element, prefix), r.child(e));
      ref.push_back(std::move(element));
    }
  };
  f.text = [&ref, entry, key] {
    std::string s;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      T copy = ref[i];  // the table binds to a mutable element; text() only reads it
      s += "{" + tableText(entry(copy, key + "[" + std::to_string(i) + "]")) + "}";
    }
    return s;
  };
  return f;
}

}  // namespace

Table boxFields(BoxObstacle& b, const std::string& p) {
  return {textField(p + ".name", b.name),
          required(arrayField(p + ".center_m", b.center_m, anyValue())),
          required(arrayField(p + ".size_m", b.size_m, positive())),
          realField(p + ".yaw_rad", b.yaw_rad, anyValue()),
          realField(p + ".height_m", b.height_m, positive())};
}

Table shelfFields(ShelfUnit& u, const std::string& p) {
  return {textField(p + ".name", u.name),
          required(arrayField(p + ".center_m", u.center_m, anyValue())),
          required(arrayField(p + ".size_m", u.size_m, positive())),
          realField(p + ".yaw_rad", u.yaw_rad, anyValue()),
          realField(p + ".front_yaw_rad", u.front_yaw_rad, anyValue()),
          realField(p + ".height_m", u.height_m, positive()),
          realsField(p + ".board_heights_m", u.board_heights_m, positive())};
}

Table blockFields(Block& b, const std::string& p) {
  return {required(arrayField(p + ".center_m", b.center_m, anyValue())),
          realField(p + ".size_m", b.size_m, positive())};
}

Table itemFields(Item& it, const std::string& p) {
  return {required(textField(p + ".kind", it.kind)),
          required(arrayField(p + ".center_m", it.center_m, anyValue())),
          required(arrayField(p + ".size_m", it.size_m, positive())),
          required(arrayField(p + ".color_rgb", it.color_rgb, probability()))};
}

Table worldFields(World& w) {
  return {arrayField("world.floor.size_m", w.floor_size_m, positive()),
          arrayField("world.floor.center_m", w.floor_center_m, anyValue()),
          listField("world.walls", w.walls, boxFields),
          listField("world.shelves", w.shelves, shelfFields),
          listField("world.tables", w.tables, boxFields),
          listField("world.blocks", w.blocks, blockFields),
          listField("world.items", w.items, itemFields)};
}

}  // namespace ab
