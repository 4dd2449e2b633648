// Reading a Webots node's fields as the importer needs them: numbers of a given count, positive
// sizes and lists, colours, strings, the first child node, and the node's local transform
// (translation, full axis-angle rotation with rounded axis permutations made exact, a
// Transform's scale). Bad values are InputErrors naming the file, line and Type.field.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "robot/api/store_plan.hpp"
#include "webots/importer/webots_parser.hpp"

namespace ab {

class WbtFieldReader {
 public:
  explicit WbtFieldReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const WbtNode& n, const std::string& field, const std::string& what) const;
  // `count` numbers, or `fallback` when the field is absent.
  std::vector<double> numbers(const WbtNode& n, const std::string& field, std::size_t count,
                              std::vector<double> fallback) const;
  std::vector<double> positiveList(const WbtNode& n, const std::string& field,
                                   std::vector<double> fallback) const;
  Eigen::Vector3d positive3(const WbtNode& n, const std::string& field,
                            Eigen::Vector3d fallback) const;
  double positive(const WbtNode& n, const std::string& field, double fallback) const;
  std::optional<Vec3> color(const WbtNode& n, const std::string& field) const;
  std::string text(const WbtNode& n, const std::string& field, std::string fallback) const;
  const WbtNode* child(const WbtNode& n, const std::string& field) const;
  // translation, rotation (axis x y z, angle) and, for Transform, scale, relative to the parent.
  Eigen::Affine3d local(const WbtNode& n) const;

 protected:
  const std::string& source_;
};

}  // namespace ab
