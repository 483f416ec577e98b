#include "engine/gaze/outline.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace intentscope::gaze {

namespace {

inline double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

Outline::Outline(std::size_t max_vertices, std::size_t max_edges) {
  const std::size_t n = max_vertices + max_edges;
  candidates_.resize(n);
  candidates_3d_.resize(n);
  order_.resize(n);
  hull_.resize(2 * n + 1);
  point_.resize(n);
  line_.resize(n);
  next_.resize(max_vertices);
  front_.resize(max_edges);  // a polyhedron has fewer faces than edges
}

void Outline::Build(std::span<const Eigen::Vector3d> vertices, std::span<const std::pair<int, int>> edges) {
  assert(vertices.size() + edges.size() <= candidates_.size());
  std::size_t n = 0;
  auto add = [&](const Eigen::Vector3d& q) {
    candidates_3d_[n] = q;
    candidates_[n] = q.head<2>() / q.z();
    ++n;
  };
  bool clipped = false;
  for (const Eigen::Vector3d& q : vertices) {
    if (q.z() >= kNearPlane) {
      add(q);
    } else {
      clipped = true;
    }
  }
  if (clipped) {
    for (const auto& [i, j] : edges) {
      const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(i)];
      const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(j)];
      if ((a.z() < kNearPlane) == (b.z() < kNearPlane)) continue;
      add(a + (kNearPlane - a.z()) / (b.z() - a.z()) * (b - a));
    }
  }
  size_ = 0;
  if (n < 3) return;
  // Andrew's monotone chain, counter-clockwise, collinear points dropped.
  for (std::size_t i = 0; i < n; ++i) order_[i] = static_cast<int>(i);
  std::sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(n), [&](int a, int b) {
    const Eigen::Vector2d& p = candidates_[static_cast<std::size_t>(a)];
    const Eigen::Vector2d& q = candidates_[static_cast<std::size_t>(b)];
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  std::size_t k = 0;
  auto at = [&](std::size_t h) -> const Eigen::Vector2d& { return candidates_[static_cast<std::size_t>(hull_[h])]; };
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = candidates_[static_cast<std::size_t>(order_[i])];
    while (k >= 2 && Cross(at(k - 2), at(k - 1), p) <= 0.0) --k;
    hull_[k++] = order_[i];
  }
  for (std::size_t i = n - 1, floor = k + 1; i-- > 0;) {
    const Eigen::Vector2d& p = candidates_[static_cast<std::size_t>(order_[i])];
    while (k >= floor && Cross(at(k - 2), at(k - 1), p) <= 0.0) --k;
    hull_[k++] = order_[i];
  }
  Finish(k - 1);  // the last point repeats the first
}

void Outline::BuildFromSilhouette(std::span<const Eigen::Vector3d> vertices, const ConvexShape& shape,
                                  const Eigen::Vector3d& eye) {
  assert(vertices.size() <= next_.size() && shape.face_count() <= front_.size());
  for (const Eigen::Vector3d& q : vertices) {
    if (q.z() < kNearPlane) return Build(vertices, shape.edges());
  }
  for (std::size_t f = 0; f < shape.face_count(); ++f) front_[f] = shape.normal(f).dot(eye) > shape.offset(f);
  std::fill(next_.begin(), next_.begin() + static_cast<std::ptrdiff_t>(vertices.size()), -1);
  const std::span<const std::pair<int, int>> edges = shape.edges();
  std::size_t count = 0;
  int start = -1;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [left, right] = shape.edge_faces(e);
    if (front_[static_cast<std::size_t>(left)] == front_[static_cast<std::size_t>(right)]) continue;
    // Oriented with the seen face on its left, so that the edges chain.
    auto [a, b] = edges[e];
    if (!front_[static_cast<std::size_t>(left)]) std::swap(a, b);
    if (next_[static_cast<std::size_t>(a)] >= 0) return Build(vertices, edges);
    next_[static_cast<std::size_t>(a)] = b;
    ++count;
    start = a;
  }
  size_ = 0;
  if (count < 3) return Build(vertices, edges);
  std::size_t n = 0;
  for (int v = start;;) {
    candidates_3d_[n] = vertices[static_cast<std::size_t>(v)];
    candidates_[n] = candidates_3d_[n].head<2>() / candidates_3d_[n].z();
    ++n;
    v = next_[static_cast<std::size_t>(v)];
    if (v == start) break;
    if (v < 0 || n == count) return Build(vertices, edges);
  }
  if (n != count) return Build(vertices, edges);
  // Counter-clockwise from the leftmost corner, as Build's monotone chain
  // leaves it, dropping corners where the loop does not turn left as it does.
  double area = 0.0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = candidates_[i];
    const Eigen::Vector2d& q = candidates_[i + 1 == n ? 0 : i + 1];
    area += p.x() * q.y() - p.y() * q.x();
    const Eigen::Vector2d& f = candidates_[first];
    if (p.x() < f.x() || (p.x() == f.x() && p.y() < f.y())) first = i;
  }
  const bool reverse = area < 0.0;
  auto at = [&](std::size_t h) -> const Eigen::Vector2d& { return candidates_[static_cast<std::size_t>(hull_[h])]; };
  std::size_t k = 0;
  for (std::size_t j = 0; j <= n; ++j) {
    const std::size_t i = reverse ? (first + n - j % n) % n : (first + j) % n;
    const Eigen::Vector2d& p = candidates_[i];
    while (k >= 2 && Cross(at(k - 2), at(k - 1), p) <= 0.0) --k;
    hull_[k++] = static_cast<int>(i);
  }
  Finish(k - 1);
}

void Outline::Finish(std::size_t m) {
  size_ = 0;
  if (m < 3) return;
  size_ = m;
  bottom_ = top_ = 0;
  min_x_ = min_y_ = std::numeric_limits<double>::infinity();
  max_x_ = max_y_ = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m; ++i) {
    const auto a = static_cast<std::size_t>(hull_[i]);
    const auto b = static_cast<std::size_t>(hull_[i + 1]);
    point_[i] = candidates_[a];
    line_[i] = candidates_3d_[a].cross(candidates_3d_[b]);
    min_x_ = std::min(min_x_, point_[i].x());
    max_x_ = std::max(max_x_, point_[i].x());
    if (point_[i].y() < min_y_) {
      min_y_ = point_[i].y();
      bottom_ = i;
    }
    if (point_[i].y() > max_y_) {
      max_y_ = point_[i].y();
      top_ = i;
    }
  }
}

// Counter-clockwise, the chain from the lowest to the highest corner bounds
// the right side and the rest the left; both are monotone in y.
std::optional<Outline::Span> Outline::SpanAt(double y) const {
  if (empty() || !(y > min_y_ && y < max_y_)) return std::nullopt;
  auto wrap = [this](std::size_t i) { return i >= size_ ? i - size_ : i; };
  // Last corner of the chain starting at `from` (length `count`, y rising if
  // `up`) that lies at or below (rising) / above (falling) y: the edge from
  // it crosses y.
  auto search = [&](std::size_t from, std::size_t count, bool up) {
    std::size_t lo = 0, hi = count;  // corner from+lo is on the near side, from+hi beyond
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      const double my = point_[wrap(from + mid)].y();
      ((up ? my <= y : my > y) ? lo : hi) = mid;
    }
    return wrap(from + lo);
  };
  const std::size_t up_count = wrap(top_ + size_ - bottom_);
  const std::size_t right = search(bottom_, up_count, true);
  const std::size_t left = search(top_, size_ - up_count, false);
  const double x0 = LineX(line_[left], y), x1 = LineX(line_[right], y);
  if (!(x0 < x1)) return std::nullopt;
  return Span{x0, x1, static_cast<int>(left), static_cast<int>(right)};
}

}  // namespace intentscope::gaze
