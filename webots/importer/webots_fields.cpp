// Field reading of Webots nodes; see webots_fields.hpp.
#include "webots/importer/webots_fields.hpp"

#include <algorithm>
#include <cmath>

#include "robot/api/input_error.hpp"

namespace ab {
namespace {

using Eigen::Affine3d;
using Eigen::Vector3d;

// Axis permutations written with rounded numbers (Webots' converter writes the y-up to z-up
// turn as -0.577 -0.577 -0.577 -2.094) are made exact, so converted walls keep their sizes.
constexpr double kSnap = 2e-3;
Eigen::Matrix3d snapped(const Eigen::Matrix3d& r) {
  Eigen::Matrix3d s = r;
  for (int i = 0; i < 9; ++i) {
    const double v = std::round(r(i));
    if (std::abs(r(i) - v) > kSnap) return r;
    s(i) = v;
  }
  return s;
}

}  // namespace

void WbtFieldReader::fail(const WbtNode& n, const std::string& field,
                          const std::string& what) const {
  const WbtValue* v = n.field(field);
  throw InputError(source_, v ? v->line : n.line, n.type + "." + field, what);
}

std::vector<double> WbtFieldReader::numbers(const WbtNode& n, const std::string& field,
                                            std::size_t count, std::vector<double> fallback) const {
  const WbtValue* v = n.field(field);
  if (!v) return fallback;
  if (v->numbers.size() != count)
    fail(
        n, field,
        "expected " + std::to_string(count) + " numbers, got " + std::to_string(v->numbers.size()));
  for (const double x : v->numbers)
    if (!std::isfinite(x)) fail(n, field, "not a finite number");
  return v->numbers;
}

std::vector<double> WbtFieldReader::positiveList(const WbtNode& n, const std::string& field,
                                                 std::vector<double> fallback) const {
  const WbtValue* v = n.field(field);
  if (!v) return fallback;
  for (const double x : v->numbers)
    if (!std::isfinite(x) || x <= 0.0) fail(n, field, "every entry must be a positive number");
  return v->numbers;
}

Vector3d WbtFieldReader::positive3(const WbtNode& n, const std::string& field,
                                   Vector3d fallback) const {
  const std::vector<double> v = numbers(n, field, 3, {fallback[0], fallback[1], fallback[2]});
  if (v[0] <= 0.0 || v[1] <= 0.0 || v[2] <= 0.0) fail(n, field, "sizes must be positive");
  return {v[0], v[1], v[2]};
}

double WbtFieldReader::positive(const WbtNode& n, const std::string& field, double fallback) const {
  const double v = numbers(n, field, 1, {fallback})[0];
  if (v <= 0.0) fail(n, field, "must be positive");
  return v;
}

std::optional<Vec3> WbtFieldReader::color(const WbtNode& n, const std::string& field) const {
  if (!n.field(field)) return std::nullopt;
  const std::vector<double> c = numbers(n, field, 3, {1, 1, 1});
  return Vec3{std::clamp(c[0], 0.0, 1.0), std::clamp(c[1], 0.0, 1.0), std::clamp(c[2], 0.0, 1.0)};
}

std::string WbtFieldReader::text(const WbtNode& n, const std::string& field,
                                 std::string fallback) const {
  const WbtValue* v = n.field(field);
  return v && !v->strings.empty() ? v->strings.front() : fallback;
}

const WbtNode* WbtFieldReader::child(const WbtNode& n, const std::string& field) const {
  const WbtValue* v = n.field(field);
  return v && !v->nodes.empty() ? v->nodes.front() : nullptr;
}

Affine3d WbtFieldReader::local(const WbtNode& n) const {
  const std::vector<double> t = numbers(n, "translation", 3, {0, 0, 0});
  const std::vector<double> r = numbers(n, "rotation", 4, {0, 0, 1, 0});
  Affine3d pose = Affine3d::Identity();
  pose.translate(Vector3d(t[0], t[1], t[2]));
  const Vector3d axis(r[0], r[1], r[2]);
  if (axis.norm() > 0.0)
    pose.rotate(snapped(Eigen::AngleAxisd(r[3], axis.normalized()).toRotationMatrix()));
  else if (r[3] != 0.0)
    fail(n, "rotation", "the rotation axis has length zero");
  if (n.type == "Transform" && n.field("scale")) pose.scale(positive3(n, "scale", {1, 1, 1}));
  return pose;
}

}  // namespace ab
