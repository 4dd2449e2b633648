// Box2D-exact ray casting against the static polygons, culled per fan; see ray_caster.hpp.
#include "sim/world/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ab {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Culling margins. Box2D works in float: the origin and end points are rounded to ~1e-6 m and
// the polygon frame transform adds a few float roundings more, so a ray that Box2D sees hit a
// box can pass up to ~1e-5 m outside it in exact arithmetic. The margins below are far wider,
// so culling never drops a ray Box2D would report; extra candidates only cost time.
constexpr double kDistanceMargin_m = 1e-3;
constexpr double kAngleMargin_rad = 1e-5;
constexpr double kAnglePerDistance_rad_m = 4e-6;

// b2World::RayCast's callback keeping the nearest static hit.
class NearestStatic final : public b2RayCastCallback {
 public:
  float fraction = kNoHit;
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float f) override {
    if (fixture->GetBody()->GetType() != b2_staticBody) return -1.0f;  // ignore, go on
    if (f < fraction) fraction = f;
    return f;  // clip the ray to this hit, as Box2D's closest-hit example does
  }
};

}  // namespace

StaticRayCaster::StaticRayCaster(const b2World& world) {
  for (const b2Body* body = world.GetBodyList(); body != nullptr; body = body->GetNext()) {
    if (body->GetType() != b2_staticBody) continue;
    for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (f->GetType() != b2Shape::e_polygon) {
        throw std::invalid_argument("StaticRayCaster supports polygon fixtures only");
      }
      const auto* shape = static_cast<const b2PolygonShape*>(f->GetShape());
      Polygon p;
      p.xf = body->GetTransform();
      p.count = shape->m_count;
      const double c = p.xf.q.c, s = p.xf.q.s;
      for (int i = 0; i < p.count; ++i) {
        p.vertices[i] = shape->m_vertices[i];
        p.normals[i] = shape->m_normals[i];
        const double vx = shape->m_vertices[i].x, vy = shape->m_vertices[i].y;
        p.world_x[i] = p.xf.p.x + c * vx - s * vy;
        p.world_y[i] = p.xf.p.y + s * vx + c * vy;
        p.center_x += p.world_x[i] / p.count;
        p.center_y += p.world_y[i] / p.count;
      }
      polys_.push_back(p);
    }
  }
  scratch_.reserve(polys_.size());
}

// The ray-independent half of b2PolygonShape::RayCast, with the same float operations in the
// same order: the origin in the polygon frame and each edge's numerator.
void StaticRayCaster::prepare(const Polygon& poly, b2Vec2 p1, b2Vec2& p1_local, float* numerators) {
  const b2Vec2 t = p1 - poly.xf.p;
  p1_local = b2MulT(poly.xf.q, t);
  for (int i = 0; i < poly.count; ++i)
    numerators[i] = b2Dot(poly.normals[i], poly.vertices[i] - p1_local);
}

// The ray-dependent half of b2PolygonShape::RayCast (Box2D 2.4.1) with maxFraction = 1.
float StaticRayCaster::castPrepared(const Polygon& poly, b2Vec2 p1_local, const float* numerators,
                                    b2Vec2 p2) {
  const b2Vec2 p2_local = b2MulT(poly.xf.q, p2 - poly.xf.p);
  const b2Vec2 d = p2_local - p1_local;
  float lower = 0.0f, upper = 1.0f;
  int index = -1;
  for (int i = 0; i < poly.count; ++i) {
    const float numerator = numerators[i];
    const float denominator = b2Dot(poly.normals[i], d);
    if (denominator == 0.0f) {
      if (numerator < 0.0f) return kNoHit;
    } else if (denominator < 0.0f && numerator < lower * denominator) {
      lower = numerator / denominator;  // the segment enters this half-plane
      index = i;
    } else if (denominator > 0.0f && numerator < upper * denominator) {
      upper = numerator / denominator;  // the segment leaves this half-plane
    }
    if (upper < lower) return kNoHit;
  }
  return index >= 0 ? lower : kNoHit;
}

float StaticRayCaster::cast(b2Vec2 p1, b2Vec2 p2) const {
  float best = kNoHit;
  b2Vec2 p1_local;
  float numerators[b2_maxPolygonVertices];
  for (const Polygon& poly : polys_) {
    prepare(poly, p1, p1_local, numerators);
    best = std::min(best, castPrepared(poly, p1_local, numerators, p2));
  }
  return best;
}

void StaticRayCaster::castRange(const Candidate& c, const RayFan& fan, int first, int last,
                                float* fractions) const {
  const Polygon& poly = polys_[c.poly];
  for (int i = first; i <= last; ++i) {
    // A ray that already hit closer than this polygon can possibly be cannot change.
    if (static_cast<double>(fractions[i]) * fan.length_m < c.dmin_m) continue;
    const float f = castPrepared(poly, c.p1_local, c.numerators, fan.ends[i]);
    if (f < fractions[i]) fractions[i] = f;
  }
}

void StaticRayCaster::castFan(const RayFan& fan, float* fractions) {
  std::fill(fractions, fractions + fan.count, kNoHit);
  if (fan.count <= 0) return;
  const double ox = fan.origin.x, oy = fan.origin.y;
  const int n = fan.count;
  scratch_.clear();
  for (int k = 0; k < static_cast<int>(polys_.size()); ++k) {
    const Polygon& p = polys_[k];
    // Distance from the origin to the convex polygon (0 when inside).
    bool inside = true;
    double dist2 = INFINITY;
    for (int i = 0; i < p.count; ++i) {
      const int j = i + 1 < p.count ? i + 1 : 0;
      const double ex = p.world_x[j] - p.world_x[i], ey = p.world_y[j] - p.world_y[i];
      const double wx = ox - p.world_x[i], wy = oy - p.world_y[i];
      if (ex * wy - ey * wx < 0.0) inside = false;  // counter-clockwise polygon: right of edge
      const double len2 = ex * ex + ey * ey;
      const double u = std::clamp((wx * ex + wy * ey) / len2, 0.0, 1.0);
      const double dx = wx - u * ex, dy = wy - u * ey;
      dist2 = std::min(dist2, dx * dx + dy * dy);
    }
    const double dist = inside ? 0.0 : std::sqrt(dist2);
    if (dist > fan.length_m + kDistanceMargin_m) continue;
    Candidate c;
    c.poly = k;
    c.dmin_m = dist - kDistanceMargin_m;
    if (dist <= kDistanceMargin_m) {
      c.first = 0;  // too close to bound the angles safely: test every ray
      c.last = n - 1;
    } else {
      // Angular extent seen from the origin, relative to the direction of the centre (the
      // origin is outside the convex polygon, so the extent is one interval shorter than pi).
      const double cx = p.center_x - ox, cy = p.center_y - oy;
      double lo = INFINITY, hi = -INFINITY;
      for (int i = 0; i < p.count; ++i) {
        const double vx = p.world_x[i] - ox, vy = p.world_y[i] - oy;
        const double a = std::atan2(cx * vy - cy * vx, cx * vx + cy * vy);
        lo = std::min(lo, a);
        hi = std::max(hi, a);
      }
      const double eps = kAngleMargin_rad + kAnglePerDistance_rad_m / dist;
      double a0 = std::atan2(cy, cx) + lo - eps - fan.first_angle_rad;
      a0 -= kTwoPi * std::floor(a0 / kTwoPi);
      const double a1 = a0 + (hi - lo) + 2.0 * eps;
      c.first = static_cast<int>(std::ceil(a0 / fan.increment_rad));
      c.last = std::min(n - 1, static_cast<int>(std::floor(a1 / fan.increment_rad)));
      c.first2 = 0;
      c.last2 = std::min(n - 1, static_cast<int>(std::floor((a1 - kTwoPi) / fan.increment_rad)));
      if (c.first > c.last && c.last2 < 0) continue;
    }
    prepare(p, fan.origin, c.p1_local, c.numerators);
    scratch_.push_back(c);
  }
  // Nearest first, so that most rays are settled by the first polygon they meet.
  std::sort(scratch_.begin(), scratch_.end(), [](const Candidate& a, const Candidate& b) {
    return a.dmin_m != b.dmin_m ? a.dmin_m < b.dmin_m : a.poly < b.poly;
  });
  for (const Candidate& c : scratch_) {
    castRange(c, fan, c.first, c.last, fractions);
    castRange(c, fan, c.first2, c.last2, fractions);
  }
}

float box2dRayCast(const b2World& world, b2Vec2 p1, b2Vec2 p2) {
  NearestStatic callback;
  world.RayCast(&callback, p1, p2);
  return callback.fraction;
}

}  // namespace ab
