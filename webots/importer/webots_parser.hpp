// Reading Webots world files (.wbt, R2022b/R2023, VRML97-like syntax) into a generic tree of
// nodes and fields, with DEF/USE resolved, `hidden` fields kept apart and EXTERNPROTO lines
// listed. No knowledge of what the nodes mean: webots_import.hpp turns the tree into a World.
#pragma once

#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace ab {

struct WbtNode;

// A field's value as written: numbers, strings, booleans (TRUE/FALSE) and nodes, in any mix
// (an MF field in brackets may hold several). USE nodes point at their DEF.
struct WbtValue {
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::vector<bool> booleans;
  std::vector<const WbtNode*> nodes;
  int line = 0;
};

struct WbtField {
  std::string name;
  WbtValue value;
};

struct WbtNode {
  std::string type;  // e.g. "Solid", "Cabinet", "TiagoSteel"
  std::string def;   // DEF name, or ""
  int line = 0;
  std::vector<WbtField> fields;         // in file order; a repeated field: the last one counts
  std::vector<WbtField> hidden_fields;  // `hidden name value` (Webots' saved physics state)

  // The last field of that name, or null.
  const WbtValue* field(std::string_view name) const;
};

struct WbtDocument {
  std::string header;                     // first line, e.g. "#VRML_SIM R2023a utf8"
  std::vector<std::string> externprotos;  // EXTERNPROTO urls, in order
  std::vector<const WbtNode*> roots;      // top-level nodes in order (USE roots included)
  std::size_t node_count = 0;             // nodes written in the file (USEs not counted)
  std::deque<WbtNode> storage;            // owns every node; addresses stay valid
};

// Parses a world. Throws InputError(source, line, "", ...) on a syntax error: unbalanced
// brackets, a USE of an undefined DEF, a field without a value, nesting deeper than 200 nodes.
WbtDocument parseWbt(std::string_view text, const std::string& source);

}  // namespace ab
