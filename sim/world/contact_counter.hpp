// Counts the base starting to touch a static body (a wall, shelf or table): Box2D's contact
// listener, for the collisions score.
#pragma once

#include <box2d/box2d.h>

namespace ab {

// Counts the base starting to touch a static body.
class ContactCounter final : public b2ContactListener {
 public:
  b2Body* base = nullptr;
  int count = 0;
  void BeginContact(b2Contact* contact) override {
    const b2Body* a = contact->GetFixtureA()->GetBody();
    const b2Body* b = contact->GetFixtureB()->GetBody();
    if ((a == base && b->GetType() == b2_staticBody) ||
        (b == base && a->GetType() == b2_staticBody))
      ++count;
  }
};

}  // namespace ab
