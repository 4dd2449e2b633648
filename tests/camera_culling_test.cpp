// The renderer's culling: frustum and occluder tests on hand-worked boxes, the run-by-run draws
// that keep llvmpipe's clipping decisions, and the pixels, which must not change at all.
#include <gtest/gtest.h>

#include <cmath>

#include "robot/camera/head_kinematics.hpp"
#include "robot/rng/rng.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "sim/camera/draw_runs.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/camera/part_culling.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

using Box = Eigen::AlignedBox3d;
using V3 = Eigen::Vector3d;

// The reference project's camera (240 x 135, hfov 2 rad): f = 120 / tan(1) = 77.06 px.
PinholeIntrinsics seedIntrinsics() { return PinholeIntrinsics::fromParams(CameraParams{}); }

// A camera at `at` looking along world +x, level: optical x (right) = -y, y (down) = -z.
Eigen::Isometry3d lookingAlongX(const V3& at) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  t.translation() = at;
  return t;
}

TEST(CameraCulling, FrustumExcludesBoxesBehindBesideAndBeyond) {
  const ViewFrustum f(seedIntrinsics(), lookingAlongX(V3::Zero()), 0.05, 40.0);
  EXPECT_FALSE(f.excludes(Box(V3(4.9, -0.1, -0.1), V3(5.1, 0.1, 0.1))));   // straight ahead
  EXPECT_TRUE(f.excludes(Box(V3(-5.1, -0.1, -0.1), V3(-4.9, 0.1, 0.1))));  // behind
  // At 5 m ahead and 20 m to the left, u = 77.06 * -20 / 5 + 120 = -188 px.
  EXPECT_TRUE(f.excludes(Box(V3(4.9, 19.9, -0.1), V3(5.1, 20.1, 0.1))));
  // The view is widened by 2 px: a box whose nearest corner is at u = 77.06 * -8.008 / 5.1 + 120
  // = -1.0 px is kept, one from y = 8.2 (u = -3.9 px) is not.
  EXPECT_FALSE(f.excludes(Box(V3(4.9, 8.008, -0.1), V3(5.1, 8.5, 0.1))));
  EXPECT_TRUE(f.excludes(Box(V3(4.9, 8.2, -0.1), V3(5.1, 8.5, 0.1))));
  EXPECT_FALSE(f.excludes(Box(V3(-1, -0.1, -0.1), V3(1, 0.1, 0.1))));  // across the camera
  EXPECT_TRUE(f.excludes(Box(V3(50, -0.1, -0.1), V3(51, 0.1, 0.1))));  // beyond the far plane
}

// A panel 2 cm thick in the y-z plane at x = 3 (its faces at x = 2.99 and 3.01), 4 m wide and
// 2 m high, seen from (0, 0, 1).
MeshPart panel() {
  MeshPart p;
  p.occluder = true;
  p.center_m = V3(3.0, 0.0, 1.0);
  p.half_m = V3(0.01, 2.0, 1.0);
  p.bounds_m = Box(p.center_m - p.half_m, p.center_m + p.half_m);
  return p;
}

MeshPart boxPart(const V3& lo, const V3& hi) {
  MeshPart p;
  p.bounds_m = Box(lo, hi);
  p.center_m = 0.5 * (lo + hi);
  p.half_m = 0.5 * (hi - lo);
  return p;
}

bool hiddenByPanel(const V3& camera, const MeshPart& target) {
  std::vector<OccluderFace> faces;
  OccluderFace::cameraFacing(panel(), camera, faces);
  const CullingTolerances tol = CullingTolerances::forView(seedIntrinsics(), 0.05, 40.0);
  const CullTarget t = CullTarget::of(target, camera);
  for (const OccluderFace& f : faces)
    if (f.hides(t, tol)) return true;
  return false;
}

TEST(CameraCulling, OnlyTheBigFaceTowardsTheCameraOccludes) {
  std::vector<OccluderFace> faces;
  OccluderFace::cameraFacing(panel(), V3(0, 0, 1), faces);
  EXPECT_EQ(faces.size(), 1u);  // the x = 2.99 face; the thin edges are left out
  faces.clear();
  OccluderFace::cameraFacing(panel(), V3(2.8, 0, 1), faces);  // 0.19 m from it: too near
  EXPECT_TRUE(faces.empty());
}

TEST(CameraCulling, PanelHidesWhatIsWhollyInItsShadow) {
  const V3 cam(0, 0, 1);
  // Corner rays cross x = 2.99 at y = 0.5 * 2.99 / 3.5 = 0.43 and z within 1 +- 0.43.
  EXPECT_TRUE(hiddenByPanel(cam, boxPart(V3(3.5, -0.5, 0.5), V3(4.0, 0.5, 1.5))));
  // Touching the panel's back face (1 cm past its far side, 2 cm past the near face).
  EXPECT_TRUE(hiddenByPanel(cam, boxPart(V3(3.01, -0.5, 0.5), V3(3.5, 0.5, 1.5))));
  // Rising to z = 3: that corner's ray crosses at z = 1 + 2 * 2.99 / 3.5 = 2.7 > 2.
  EXPECT_FALSE(hiddenByPanel(cam, boxPart(V3(3.5, -0.5, 0.5), V3(4.0, 0.5, 3.0))));
  // Reaching past the side: y = 3 crosses at 3 * 2.99 / 3.5 = 2.56 > 2.
  EXPECT_FALSE(hiddenByPanel(cam, boxPart(V3(3.5, 1.0, 0.5), V3(4.0, 3.0, 1.5))));
  // Starting in the face's own plane: no depth gap to rely on.
  EXPECT_FALSE(hiddenByPanel(cam, boxPart(V3(2.99, -0.5, 0.5), V3(3.5, 0.5, 1.5))));
  // In front of the panel.
  EXPECT_FALSE(hiddenByPanel(cam, boxPart(V3(1.0, -0.5, 0.5), V3(1.5, 0.5, 1.5))));
}

TEST(CameraCulling, FacesSeenEdgeOnAreNeverCulled) {
  // A plate whose top (z = 1) is 0.5 mm below the camera: its top face is seen almost edge-on,
  // so its interpolated depth is unreliable, though the plate is geometrically in the shadow.
  const MeshPart plate = boxPart(V3(3.5, -0.5, 0.99), V3(4.0, 0.5, 1.0));
  EXPECT_FALSE(hiddenByPanel(V3(0, 0, 1.0005), plate));
  EXPECT_TRUE(hiddenByPanel(V3(0, 0, 1.3), plate));  // seen from 0.3 m above its plane
}

TEST(CameraCulling, ClipSideOfPoints) {
  EXPECT_EQ(clipSide({0, 0, 0, 1}), ClipSide::kInside);
  EXPECT_EQ(clipSide({2, 0, 0, 1}), ClipSide::kOutside);
  EXPECT_EQ(clipSide({0, 0, -1.5, 1}), ClipSide::kOutside);  // before the near plane
  EXPECT_EQ(clipSide({1, 0, 0, 1}), ClipSide::kUnsure);      // on the boundary
}

// A mesh of `parts` parts of 36 vertices each, part k's vertices all at positions[k].
SceneMesh flatMesh(const std::vector<V3>& positions) {
  SceneMesh m;
  for (const V3& p : positions) {
    MeshPart part;
    part.first_vertex = m.vertices();
    part.vertex_count = 36;
    part.bounds_m = Box(p, p);
    for (int v = 0; v < 36; ++v) {
      for (int c = 0; c < 3; ++c) m.xyz.push_back(static_cast<float>(p[c]));
      m.rgba.insert(m.rgba.end(), {1, 2, 3, 4});
    }
    m.parts.push_back(part);
  }
  return m;
}

TEST(CameraCulling, RunsKeepTheirClippingWithAWitness) {
  // Clip space = world here: inside when |x|, |y|, |z| < 1 (w = 1).
  const Eigen::Matrix4d id = Eigen::Matrix4d::Identity();
  std::vector<float> xyz;
  std::vector<std::uint8_t> rgba;
  std::vector<RunDraw> draws;
  const SceneMesh out_middle = flatMesh({V3(0, 0, 0), V3(5, 0, 0), V3(0.5, 0, 0)});
  buildRunDraws(out_middle, {1, 1, 1}, id, xyz, rgba, draws);
  ASSERT_EQ(draws.size(), 1u);  // nothing culled: the mesh as it is
  EXPECT_TRUE(draws[0].from_mesh);
  EXPECT_EQ(draws[0].count, 108u);
  // Culling the part outside the clip volume: the run kept it clipped, so a witness triangle
  // (3 vertices on one of its vertices) follows the 72 kept vertices.
  buildRunDraws(out_middle, {1, 0, 1}, id, xyz, rgba, draws);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_FALSE(draws[0].from_mesh);
  EXPECT_EQ(draws[0].count, 75u);
  EXPECT_EQ(xyz[3 * 72], 5.0f);
  // Culling the part inside: no witness.
  buildRunDraws(out_middle, {1, 1, 0}, id, xyz, rgba, draws);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].count, 72u);
  EXPECT_EQ(rgba.size(), 4u * 72u);
}

TEST(CameraCulling, RunsFollowMesasSplitEvery4095Vertices) {
  // 139 parts of 36 vertices: 5004 vertices, runs [0, 4095) and [4095, 5004); part 113
  // (vertices 4068 .. 4104) straddles the cut.
  const SceneMesh m = flatMesh(std::vector<V3>(139, V3::Zero()));
  const Eigen::Matrix4d id = Eigen::Matrix4d::Identity();
  std::vector<float> xyz;
  std::vector<std::uint8_t> rgba;
  std::vector<RunDraw> draws;
  std::vector<std::uint8_t> visible(139, 1);
  buildRunDraws(m, visible, id, xyz, rgba, draws);
  ASSERT_EQ(draws.size(), 2u);
  EXPECT_EQ(draws[0].first, 0u);
  EXPECT_EQ(draws[0].count, 4095u);
  EXPECT_EQ(draws[1].first, 4095u);
  EXPECT_EQ(draws[1].count, 909u);
  visible[113] = 0;
  buildRunDraws(m, visible, id, xyz, rgba, draws);
  ASSERT_EQ(draws.size(), 2u);
  EXPECT_EQ(draws[0].count, 4068u);  // part 113's first 27 vertices dropped
  EXPECT_EQ(draws[1].count, 900u);   // and its last 9
  EXPECT_EQ(xyz.size(), 3u * (4068u + 900u));
}

class CameraCullingRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { applyLlvmpipeSettings(); }
};

TEST_F(CameraCullingRender, CulledFramesEqualFullFramesByteForByte) {
  const Scenario s = loadScenario("").configs.at(0);
  const PinholeIntrinsics k = PinholeIntrinsics::fromParams(s.robot.camera);
  CameraRenderer culled(k.width_px, k.height_px), full(k.width_px, k.height_px);
  culled.loadScene(s.world, s.world.blocks);
  full.loadScene(s.world, s.world.blocks);
  full.setCulling(false);
  RenderedFrame a, b;
  Rng rng(7, Stream::Camera);
  std::size_t drawn = 0;
  int frames = 0;
  auto check = [&](const Pose2& pose, const HeadJoints& j) {
    const Eigen::Isometry3d cam = cameraInWorld(pose, j);
    culled.render(k, cam, a);
    full.render(k, cam, b);
    ASSERT_EQ(a.rgba, b.rgba) << "pose " << pose.x_m << " " << pose.y_m << " " << pose.yaw_rad;
    drawn += culled.partsDrawn();
    ++frames;
  };
  // Along the four aisles both ways, head level and tilted down as the stack looks at boards.
  for (const double y : {5.8, 2.4, -2.0, -5.8})
    for (int i = 0; i < 6; ++i)
      for (const double yaw : {0.0, 3.14159}) check({-5.0 + 3.0 * i, y, yaw}, {0.35, 0.0, -0.35});
  const std::size_t aisle_drawn = drawn;
  // And anywhere in the store, looking anywhere.
  for (int i = 0; i < 40; ++i)
    check({rng.uniform(-14.5, 14.0), rng.uniform(-7.6, 7.3), rng.uniform(-3.2, 3.2)},
          {rng.uniform(0.0, 0.35), rng.uniform(-1.3, 1.3), rng.uniform(-1.0, 0.3)});
  // Poses where an earlier version changed one pixel: three where skipping out-of-view parts
  // changed which of Mesa's vertex runs were clipped (a triangle seen edge-on then passed the
  // other path's back-face test), two where a board seen edge-on drew in front of the panel
  // that hides it (its interpolated depth was centimetres off).
  check({4.3657812100512601, 0.56633268161773387, 1.6317477173450974},
        {0.018334618896697141, 1.2769368200687687, -0.38313791032774858});
  check({-13.349918649442643, 4.9023780275989797, 0.55298297800188734},
        {0.021430278391846233, 0.05731374625976482, -0.097346923546685504});
  check({-11.080558141243319, 0.42139195058139478, 0.37384995104859803},
        {0.0022099680707141911, 0.38132971716485797, -0.094564749209584464});
  check({8.1925699949738267, 7.1685103236588841, 2.7782547301513754},
        {0.33555086794481342, 0.93276357854140257, -0.47666558321364993});
  check({2.3266829285109694, -2.7386255131610504, 0.57385553539930434},
        {0.048385173222615332, -0.63876098239535062, -0.5766560643421681});
  // In the aisles culling draws well under half of the scene's parts.
  EXPECT_LT(aisle_drawn, 48 * culled.partCount() / 2);
  EXPECT_EQ(frames, 93);
}

}  // namespace
}  // namespace ab
