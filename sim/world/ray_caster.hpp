// A fast ray caster for the static geometry that returns exactly what Box2D's b2World::RayCast
// returns: it repeats b2PolygonShape::RayCast's float arithmetic on Box2D's own polygon data.
#pragma once

#include <box2d/box2d.h>

#include <vector>

namespace ab {

// A fan of rays from one origin, as a lidar sweep casts them. Ray i runs from `origin` to
// `ends[i]`; its direction is about first_angle_rad + i * increment_rad (world frame) and its
// length about length_m. Those two are used only to cull: the hit itself comes from the float
// end points, so the fraction equals Box2D's for the same (origin, end) pair.
struct RayFan {
  b2Vec2 origin{0.0f, 0.0f};
  const b2Vec2* ends = nullptr;
  int count = 0;
  double first_angle_rad = 0.0;
  double increment_rad = 0.0;  // > 0
  double length_m = 0.0;
};

// Fraction value meaning "no hit within the segment".
inline constexpr float kNoHit = 2.0f;

class StaticRayCaster {
 public:
  // Copies the polygon fixtures of every static body in `world` (transform, vertices, normals
  // exactly as Box2D stores them). Shapes other than polygons are rejected with
  // std::invalid_argument: the store has none.
  explicit StaticRayCaster(const b2World& world);

  // Nearest hit along p1 -> p2 as a fraction in [0, 1], or kNoHit. Like Box2D, a segment that
  // starts inside a polygon does not hit that polygon.
  float cast(b2Vec2 p1, b2Vec2 p2) const;

  // The whole fan: fractions[i] for ray i (kNoHit when it hits nothing). Culls polygons by
  // distance and angular extent once per fan, then visits them nearest first, skipping rays
  // that already hit something closer.
  void castFan(const RayFan& fan, float* fractions);

  int polygonCount() const { return static_cast<int>(polys_.size()); }

 private:
  struct Polygon {
    b2Transform xf;
    int count = 0;
    b2Vec2 vertices[b2_maxPolygonVertices];
    b2Vec2 normals[b2_maxPolygonVertices];
    double world_x[b2_maxPolygonVertices];  // vertices in the world frame (culling only)
    double world_y[b2_maxPolygonVertices];
    double center_x = 0.0, center_y = 0.0;
  };
  // Per-fan data of one polygon that survived the range cull.
  struct Candidate {
    int poly = 0;
    double dmin_m = 0.0;          // lower bound on the distance of any hit
    int first = 0, last = -1;     // ray index range of the angular extent
    int first2 = 0, last2 = -1;   // second range when the extent wraps past ray 0
    b2Vec2 p1_local{0.0f, 0.0f};  // the origin in the polygon's frame (Box2D's p1)
    float numerators[b2_maxPolygonVertices];
  };

  static void prepare(const Polygon& poly, b2Vec2 p1, b2Vec2& p1_local, float* numerators);
  static float castPrepared(const Polygon& poly, b2Vec2 p1_local, const float* numerators,
                            b2Vec2 p2);
  void castRange(const Candidate& c, const RayFan& fan, int first, int last,
                 float* fractions) const;

  std::vector<Polygon> polys_;
  std::vector<Candidate> scratch_;  // per-fan working set, reused to avoid allocation
};

// The reference: b2World::RayCast's nearest hit on static fixtures as a fraction, or kNoHit.
float box2dRayCast(const b2World& world, b2Vec2 p1, b2Vec2 p2);

}  // namespace ab
