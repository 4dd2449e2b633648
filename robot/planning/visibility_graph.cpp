// Visibility graph over blocked-cell corners and Dijkstra on it (see visibility_graph.hpp).
#include "robot/planning/visibility_graph.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "robot/planning/cspace.hpp"

namespace ab {

VisibilityGraph::VisibilityGraph(BinaryGrid cspace) : cspace_(std::move(cspace)) {
  const GridGeometry& g = cspace_.geometry;
  for (int j = 0; j <= g.height; ++j)
    for (int i = 0; i <= g.width; ++i) {
      // The four cells around vertex (i, j), by quadrant (sx, sy).
      const bool b_mm = cspace_.blocked(i - 1, j - 1), b_pm = cspace_.blocked(i, j - 1);
      const bool b_mp = cspace_.blocked(i - 1, j), b_pp = cspace_.blocked(i, j);
      const int n = b_mm + b_pm + b_mp + b_pp;
      const bool diagonal = n == 2 && b_mm == b_pp;
      if (n != 1 && !diagonal) continue;
      Corner c{Eigen::Vector2d(i, j), 1, 1};
      if (b_mm)
        c = {c.q, -1, -1};
      else if (b_pm)
        c = {c.q, 1, -1};
      else if (b_mp)
        c = {c.q, -1, 1};
      corners_.push_back(c);
    }
  adjacency_.resize(corners_.size());
  for (std::size_t a = 0; a < corners_.size(); ++a)
    for (std::size_t b = a + 1; b < corners_.size(); ++b) {
      const Eigen::Vector2d d = corners_[b].q - corners_[a].q;
      if (!tangent(corners_[a], d) || !tangent(corners_[b], -d)) continue;
      if (!segmentFree(cspace_, corners_[a].q, corners_[b].q)) continue;
      const double len = d.norm();
      adjacency_[a].emplace_back(static_cast<int>(b), len);
      adjacency_[b].emplace_back(static_cast<int>(a), len);
    }
}

// The line through the corner along `direction` keeps the corner's blocked cell on one side:
// both obstacle edges leaving the corner, (sx, 0) and (0, sy), lie on the same side of it.
bool VisibilityGraph::tangent(const Corner& c, const Eigen::Vector2d& direction) const {
  return direction.x() * direction.y() * c.sx * c.sy <= 0.0;
}

std::size_t VisibilityGraph::edges() const {
  std::size_t n = 0;
  for (const auto& list : adjacency_) n += list.size();
  return n / 2;
}

ShortestPath VisibilityGraph::shortestPath(const Eigen::Vector2d& start_m,
                                           const Eigen::Vector2d& goal_m) const {
  const GridGeometry& g = cspace_.geometry;
  const Eigen::Vector2d s = toGrid(g, start_m);
  const Eigen::Vector2d t = toGrid(g, goal_m);
  ShortestPath out;
  if (!pointFree(cspace_, s) || !pointFree(cspace_, t)) return out;
  // Nodes 0..n-1 corners, n start, n+1 goal. Start and goal need no tangency at their own end.
  const int n = static_cast<int>(corners_.size());
  const int start = n, goal = n + 1;
  std::vector<std::pair<int, double>> from_start, to_goal;
  for (int c = 0; c < n; ++c) {
    const Eigen::Vector2d& q = corners_[c].q;
    if (tangent(corners_[c], s - q) && segmentFree(cspace_, s, q))
      from_start.emplace_back(c, (q - s).norm());
    if (tangent(corners_[c], t - q) && segmentFree(cspace_, q, t))
      to_goal.emplace_back(c, (t - q).norm());
  }
  std::vector<double> goal_link(n, -1.0);
  for (const auto& [c, len] : to_goal) goal_link[c] = len;

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n + 2, inf);
  std::vector<int> parent(n + 2, -1);
  using Item = std::pair<double, int>;  // ties broken by node index: deterministic
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[start] = 0.0;
  open.emplace(0.0, start);
  auto relax = [&](int from, int to, double len) {
    const double d = dist[from] + len;
    if (d < dist[to]) {
      dist[to] = d;
      parent[to] = from;
      open.emplace(d, to);
    }
  };
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    if (u == goal) break;
    if (u == start) {
      if (segmentFree(cspace_, s, t)) relax(start, goal, (t - s).norm());
      for (const auto& [c, len] : from_start) relax(start, c, len);
      continue;
    }
    for (const auto& [c, len] : adjacency_[u]) relax(u, c, len);
    if (goal_link[u] >= 0.0) relax(u, goal, goal_link[u]);
  }
  if (!(dist[goal] < inf)) return out;
  std::vector<Eigen::Vector2d> grid_points;
  for (int v = goal; v != -1; v = parent[v])
    grid_points.push_back(v == goal ? t : v == start ? s : corners_[v].q);
  std::reverse(grid_points.begin(), grid_points.end());
  out.found = true;
  out.points_m.push_back(start_m);
  for (std::size_t i = 1; i + 1 < grid_points.size(); ++i)
    out.points_m.push_back(toWorld(g, grid_points[i]));
  out.points_m.push_back(goal_m);
  for (std::size_t i = 1; i < out.points_m.size(); ++i)
    out.length_m += (out.points_m[i] - out.points_m[i - 1]).norm();
  return out;
}

}  // namespace ab
