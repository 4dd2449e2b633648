// Run-by-run draws of a culled mesh; see draw_runs.hpp.
#include "sim/camera/draw_runs.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace ab {
namespace {

// GL clips where one of w - x, w + x, w - y, w + y, w - z, w + z is negative (no guard band:
// llvmpipe clips x and y at the viewport when there is a depth buffer). Mesa computes them in
// float from float inputs, good to ~1e-6 of |x| + |y| + |z| + |w|; decisions keep 1e-5 away.
constexpr double kClipTolerance = 1e-5;

std::array<double, 6> planeValues(const Eigen::Vector4d& c) {
  return {c.w() - c.x(), c.w() + c.x(), c.w() - c.y(), c.w() + c.y(), c.w() - c.z(), c.w() + c.z()};
}

double scale(const Eigen::Vector4d& c) { return c.cwiseAbs().sum(); }

// The side of every point in `box`: the plane values and scale are affine and convex in the
// point, so their extremes over the box are at its corners.
ClipSide boxClipSide(const Eigen::AlignedBox3d& box, const Eigen::Matrix4d& clip_from_world) {
  std::array<double, 6> lo, hi;
  lo.fill(INFINITY);
  hi.fill(-INFINITY);
  double max_scale = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
    const Eigen::Vector4d c = clip_from_world * p.homogeneous();
    const std::array<double, 6> v = planeValues(c);
    for (int k = 0; k < 6; ++k) {
      lo[k] = std::min(lo[k], v[k]);
      hi[k] = std::max(hi[k], v[k]);
    }
    max_scale = std::max(max_scale, scale(c));
  }
  const double tol = kClipTolerance * max_scale;
  for (int k = 0; k < 6; ++k)
    if (hi[k] < -tol) return ClipSide::kOutside;  // every point is beyond plane k
  for (int k = 0; k < 6; ++k)
    if (lo[k] <= tol) return ClipSide::kUnsure;
  return ClipSide::kInside;
}

Eigen::Vector4d vertexClip(const SceneMesh& mesh, std::size_t v, const Eigen::Matrix4d& m) {
  const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3f>(&mesh.xyz[3 * v]).cast<double>();
  return m * p.homogeneous();
}

class StreamWriter {
 public:
  StreamWriter(const SceneMesh& mesh, std::vector<float>& xyz, std::vector<std::uint8_t>& rgba)
      : mesh_(mesh), xyz_(xyz), rgba_(rgba) {}
  std::size_t size() const { return xyz_.size() / 3; }
  void append(std::size_t first, std::size_t end) {
    xyz_.insert(xyz_.end(), mesh_.xyz.begin() + 3 * first, mesh_.xyz.begin() + 3 * end);
    rgba_.insert(rgba_.end(), mesh_.rgba.begin() + 4 * first, mesh_.rgba.begin() + 4 * end);
  }
  // A triangle with all three corners on vertex v: zero area, so no fragment on any path.
  void appendPoint(std::size_t v) {
    for (int k = 0; k < 3; ++k) append(v, v + 1);
  }
  void truncate(std::size_t n) {
    xyz_.resize(3 * n);
    rgba_.resize(4 * n);
  }

 private:
  const SceneMesh& mesh_;
  std::vector<float>& xyz_;
  std::vector<std::uint8_t>& rgba_;
};

// Appends the zero-area triangles that make the run [s0, s1) as clipped as in the full mesh:
// one on a skipped vertex surely outside the view volume, or, failing that, one on each skipped
// vertex too near its boundary to tell (GL then decides for those exactly as for the full mesh).
void appendClipWitnesses(const SceneMesh& mesh, const std::vector<std::uint8_t>& visible,
                         std::size_t first_part, std::size_t s0, std::size_t s1,
                         const Eigen::Matrix4d& m, StreamWriter& out) {
  std::vector<std::size_t> unsure;
  for (std::size_t q = first_part; q < mesh.parts.size(); ++q) {
    const MeshPart& part = mesh.parts[q];
    if (part.first_vertex >= s1) break;
    if (visible[q]) continue;
    const std::size_t lo = std::max(part.first_vertex, s0);
    const std::size_t hi = std::min(part.first_vertex + part.vertex_count, s1);
    const ClipSide side = boxClipSide(part.bounds_m, m);
    if (side == ClipSide::kInside) continue;
    for (std::size_t v = lo; v < hi; ++v) {
      const ClipSide vs = side == ClipSide::kOutside ? side : clipSide(vertexClip(mesh, v, m));
      if (vs == ClipSide::kOutside) {
        out.appendPoint(v);
        return;
      }
      if (vs == ClipSide::kUnsure) unsure.push_back(v);
    }
  }
  for (const std::size_t v : unsure) out.appendPoint(v);
}

}  // namespace

ClipSide clipSide(const Eigen::Vector4d& clip) {
  const double tol = kClipTolerance * scale(clip);
  const std::array<double, 6> v = planeValues(clip);
  if (std::any_of(v.begin(), v.end(), [&](double x) { return x < -tol; }))
    return ClipSide::kOutside;
  if (std::all_of(v.begin(), v.end(), [&](double x) { return x > tol; })) return ClipSide::kInside;
  return ClipSide::kUnsure;
}

void buildRunDraws(const SceneMesh& mesh, const std::vector<std::uint8_t>& visible,
                   const Eigen::Matrix4d& clip_from_world, std::vector<float>& stream_xyz,
                   std::vector<std::uint8_t>& stream_rgba, std::vector<RunDraw>& draws) {
  stream_xyz.clear();
  stream_rgba.clear();
  draws.clear();
  StreamWriter out(mesh, stream_xyz, stream_rgba);
  const std::size_t n = mesh.vertices();
  std::size_t first_part = 0;  // the first part that reaches into the current run
  for (std::size_t s0 = 0; s0 < n; s0 += kDrawRunVertices) {
    const std::size_t s1 = std::min(n, s0 + kDrawRunVertices);
    bool all = true, none = true;
    std::size_t q = first_part;
    for (; q < mesh.parts.size() && mesh.parts[q].first_vertex < s1; ++q) {
      all = all && visible[q];
      none = none && !visible[q];
    }
    if (all) {
      draws.push_back({true, s0, s1 - s0});
    } else if (!none) {  // a run with nothing to draw makes no fragment on any path
      const std::size_t start = out.size();
      for (std::size_t p = first_part; p < q; ++p) {
        const MeshPart& part = mesh.parts[p];
        if (visible[p])
          out.append(std::max(part.first_vertex, s0),
                     std::min(part.first_vertex + part.vertex_count, s1));
      }
      appendClipWitnesses(mesh, visible, first_part, s0, s1, clip_from_world, out);
      if (out.size() - start <= kDrawRunVertices) {
        draws.push_back({false, start, out.size() - start});
      } else {  // too many witnesses to stay one run: draw this run whole
        out.truncate(start);
        draws.push_back({true, s0, s1 - s0});
      }
    }
    // The next run starts with the last part here if that part goes on past s1.
    first_part = q;
    if (q > 0 && mesh.parts[q - 1].first_vertex + mesh.parts[q - 1].vertex_count > s1)
      first_part = q - 1;
  }
}

}  // namespace ab
