// The Webots object PROTOs a store world uses (food, drinks, breakfast boxes, crates), by their
// documented shapes (R2022b, z up), and the colours the importer gives textured objects, which a
// world file does not state: each PROTO's own recognition colour where it has one, else the
// dominant colour of its texture.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "sim/scenario/world.hpp"

namespace ab {

struct ProtoObject {
  std::string_view type;         // e.g. "HoneyJar"
  std::string_view name;         // the PROTO's default `name`
  Vec3 size_m{};                 // bounding box (x, y, z) at the PROTO's default `size`
  bool origin_at_base = true;    // the node's origin is the bottom centre (else the centre)
  bool has_size_field = false;   // `size` (x, y, z) overrides size_m
  bool has_color_field = false;  // `color` sets the colour (HoneyJar, PlasticCrate)
  Vec3 color_rgb{};
};

// The PROTO of that node type, or null.
const ProtoObject* findProtoObject(std::string_view type);

// The documented colour of a textured object, by its name ("beer bottle(3)", "cereal box"...):
// the first known word in it, or neutral grey for an unknown one.
Vec3 texturedColor(std::string_view name);

// "beer bottle(12)" -> "beer bottle": Webots numbers copies of a name.
std::string baseName(std::string_view name);

}  // namespace ab
