// Builds the store's static Box2D bodies; see static_geometry.hpp.
#include "sim/world/static_geometry.hpp"

#include <stdexcept>
#include <string>

namespace ab {
namespace {

void addBox(b2World& world, const std::string& name, const Vec2& center_m, const Vec2& size_m,
            double yaw_rad) {
  if (!(size_m[0] > 0.0) || !(size_m[1] > 0.0)) {
    throw std::invalid_argument("static box '" + name + "' needs a positive size");
  }
  b2BodyDef def;
  def.type = b2_staticBody;
  def.position.Set(static_cast<float>(center_m[0]), static_cast<float>(center_m[1]));
  def.angle = static_cast<float>(yaw_rad);
  b2Body* body = world.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * size_m[0]), static_cast<float>(0.5 * size_m[1]));
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.friction = 0.3f;  // base bumper sliding along a shelf
  fixture.restitution = 0.0f;
  body->CreateFixture(&fixture);
}

}  // namespace

void addStaticGeometry(b2World& world, const World& store) {
  for (const BoxObstacle& w : store.walls) addBox(world, w.name, w.center_m, w.size_m, w.yaw_rad);
  for (const ShelfUnit& s : store.shelves) addBox(world, s.name, s.center_m, s.size_m, s.yaw_rad);
  for (const BoxObstacle& t : store.tables) addBox(world, t.name, t.center_m, t.size_m, t.yaw_rad);
}

}  // namespace ab
