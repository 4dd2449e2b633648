// Tests for sim/score/cross_track: distances of points with known answers from a polyline.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/score/cross_track.hpp"

namespace ab {
namespace {

// An L-shaped route: 4 m along +x, then 4 m along +y.
const std::vector<Eigen::Vector2d> kRoute = {{0, 0}, {4, 0}, {4, 4}};

TEST(DistanceToPolyline, KnownDistances) {
  EXPECT_DOUBLE_EQ(distanceToPolyline({2, 1}, kRoute), 1.0);     // beside leg 1, inside corner
  EXPECT_DOUBLE_EQ(distanceToPolyline({2, -0.5}, kRoute), 0.5);  // other side of leg 1
  EXPECT_DOUBLE_EQ(distanceToPolyline({5, 2}, kRoute), 1.0);     // beside leg 2
  EXPECT_DOUBLE_EQ(distanceToPolyline({5, 5}, kRoute), std::sqrt(2.0));  // past the last end
  EXPECT_DOUBLE_EQ(distanceToPolyline({-3, 4}, kRoute), 5.0);            // before the first end
  EXPECT_DOUBLE_EQ(distanceToPolyline({3, 1}, kRoute), 1.0);  // equidistant from both legs
  EXPECT_DOUBLE_EQ(distanceToPolyline({4, 2}, kRoute), 0.0);  // on the route
}

TEST(CrossTrack, RmseAndMax) {
  // Distances 1, 0.5, 1, 5 → RMSE √((1 + 0.25 + 1 + 25)/4), max 5.
  const std::vector<Pose2> path = {{2, 1, 0.3}, {2, -0.5, 0}, {5, 2, 0}, {-3, 4, 0}};
  const CrossTrackResult r = crossTrack(path, kRoute);
  EXPECT_EQ(r.count, 4u);
  EXPECT_DOUBLE_EQ(r.rmse_m, std::sqrt(27.25 / 4.0));
  EXPECT_DOUBLE_EQ(r.max_m, 5.0);
}

TEST(CrossTrack, PathOnRouteIsZero) {
  const std::vector<Pose2> path = {{0, 0, 0}, {1.5, 0, 0}, {4, 0, 1.57}, {4, 3.25, 1.57}};
  const CrossTrackResult r = crossTrack(path, kRoute);
  EXPECT_EQ(r.rmse_m, 0.0);
  EXPECT_EQ(r.max_m, 0.0);
}

TEST(CrossTrack, DegenerateRoutes) {
  const std::vector<Eigen::Vector2d> point = {{1, 1}};
  EXPECT_DOUBLE_EQ(distanceToPolyline({4, 5}, point), 5.0);
  // A repeated waypoint makes a zero-length segment; it must act as a point, not divide by 0.
  const std::vector<Eigen::Vector2d> repeated = {{1, 1}, {1, 1}, {1, 3}};
  EXPECT_DOUBLE_EQ(distanceToPolyline({1, 0}, repeated), 1.0);
  EXPECT_DOUBLE_EQ(distanceToPolyline({2, 2}, repeated), 1.0);
  EXPECT_THROW(distanceToPolyline({0, 0}, std::span<const Eigen::Vector2d>{}),
               std::invalid_argument);
  const std::vector<Pose2> path = {{0, 0, 0}};
  EXPECT_THROW(crossTrack(path, std::span<const Eigen::Vector2d>{}), std::invalid_argument);
}

TEST(CrossTrack, EmptyPathIsNotMeasured) {
  const CrossTrackResult r = crossTrack(std::span<const Pose2>{}, kRoute);
  EXPECT_EQ(r.count, 0u);
  EXPECT_TRUE(std::isnan(r.rmse_m));
  EXPECT_TRUE(std::isnan(r.max_m));
}

}  // namespace
}  // namespace ab
