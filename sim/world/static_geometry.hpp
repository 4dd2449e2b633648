// The store's static geometry as Box2D bodies: walls, shelf units and tables become static
// boxes in the simulation's b2World (the lidar's ray caster reads them back from there).
#pragma once

#include <box2d/box2d.h>

#include "sim/scenario/world.hpp"

namespace ab {

// Adds one static body with one box fixture per wall, shelf unit and table. Each body sits at
// the box's centre with the box's yaw, so its polygon is exactly (±hx, ±hy) in body frame.
// Throws std::invalid_argument for a box with a non-positive size.
void addStaticGeometry(b2World& world, const World& store);

}  // namespace ab
