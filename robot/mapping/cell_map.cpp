// Binary views of a three-state map; see cell_map.hpp.
#include "robot/mapping/cell_map.hpp"

namespace ab {
namespace {

BinaryGrid view(const CellMap& map, bool unknown_blocks) {
  BinaryGrid g;
  g.geometry = map.geometry;
  g.occupied.resize(map.cells.size());
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    const Cell c = map.cells[i];
    g.occupied[i] = (c == Cell::Occupied || (unknown_blocks && c == Cell::Unknown)) ? 1 : 0;
  }
  return g;
}

}  // namespace

BinaryGrid unknownAsObstacle(const CellMap& map) { return view(map, true); }
BinaryGrid unknownAsFree(const CellMap& map) { return view(map, false); }

std::vector<std::uint8_t> observedMask(const CellMap& map) {
  std::vector<std::uint8_t> m(map.cells.size());
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = map.cells[i] != Cell::Unknown ? 1 : 0;
  return m;
}

}  // namespace ab
