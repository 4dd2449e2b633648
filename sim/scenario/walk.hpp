// Walking a YAML tree against a field table: every key must be a field or a group of fields
// (unknown keys are errors with a suggestion), duplicates are errors, list entries are objects.
#pragma once

#include <string>

#include "sim/scenario/fields.hpp"

namespace ab {

// Reads the map `node` (the group `prefix`, "" = the whole file) into the table's fields.
// A null node counts as an empty map, so `robot:` with nothing under it is fine.
void walkMap(const YAML::Node& node, const std::string& prefix, const Table& table,
             const Reader& r);

// Reads one list entry (e.g. a wall) into `table`, whose keys start with `prefix`; every
// required field must be present.
void readObject(const YAML::Node& node, const std::string& prefix, const Table& table,
                const Reader& r);

// "key=value\n" for every field, in table order: the canonical text behind digests.
std::string tableText(const Table& table);

}  // namespace ab
