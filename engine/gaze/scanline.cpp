#include "engine/gaze/scanline.h"

#include <algorithm>
#include <cmath>

namespace intentscope::gaze {

namespace {

// Pieces narrower than this (tangent-plane units, L ≈ 0.05 at σ = 1°) are
// where two outlines touch; they own nothing.
constexpr double kTiny = 1e-14;

}  // namespace

PairOrder::PairOrder(std::size_t max_objects) : state_(max_objects * max_objects) {}

void PairOrder::Reset(std::span<const ViewedObject> objects) {
  objects_ = objects;
  n_ = objects.size();
  std::fill(state_.begin(), state_.begin() + static_cast<std::ptrdiff_t>(n_ * n_), kUnknown);
}

void PairOrder::MarkMixed(int i, int j) { state(std::min(i, j), std::max(i, j)) = kMixed; }

int PairOrder::Front(int i, int j, double x, double y) {
  if (i > j) std::swap(i, j);
  std::int8_t& s = state(i, j);
  if (s == kFirst) return i;
  if (s == kSecond) return j;
  const double ti = objects_[static_cast<std::size_t>(i)].Entry(x, y);
  const double tj = objects_[static_cast<std::size_t>(j)].Entry(x, y);
  const int front = tj < ti ? j : i;
  // Cache only an order seen on a ray that hits both.
  if (s == kUnknown && std::isfinite(ti) && std::isfinite(tj)) s = front == i ? kFirst : kSecond;
  return front;
}

Scanline::Scanline(std::size_t max_objects, std::size_t max_creases) {
  const std::size_t marks = 2 * max_objects + max_creases;
  active_.reserve(max_objects);
  marks_.reserve(marks);
  owner_.reserve(marks + 1);
  x_.reserve(marks);
  boundary_.reserve(marks);
}

int Scanline::FrontOf(double x, double y, PairOrder* order) const {
  if (active_.empty()) return -1;
  int best = active_[0];
  for (std::size_t k = 1; k < active_.size(); ++k) best = order->Front(best, active_[k], x, y);
  return best;
}

// One piece [x0, x1] between marks: its owner, and the line of the boundary
// at x0 — the outline edge of whatever started or stopped being in front
// there, else the crease there.
void Scanline::Emit(double y, double x0, double x1, std::size_t group, PairOrder* order) {
  if (!(x1 - x0 > kTiny)) return;
  const int owner = FrontOf(0.5 * (x0 + x1), y, order);
  if (!owner_.empty() && owner_.back() == owner) return;
  if (!owner_.empty()) {
    const int previous = owner_.back();
    const Eigen::Vector3d* line = nullptr;
    for (std::size_t e = group; e < marks_.size() && marks_[e].x <= x0 + kTiny; ++e) {
      const Mark& m = marks_[e];
      if (!m.line) continue;
      if ((m.kind > 0 && m.object == owner) || (m.kind < 0 && m.object == previous)) {
        line = m.line;
        break;
      }
      if (!line || m.kind == 0) line = m.line;
    }
    x_.push_back(x0);
    boundary_.push_back(line ? *line : Eigen::Vector3d(1.0, 0.0, -x0));  // vertical if unknown
  }
  owner_.push_back(owner);
}

void Scanline::Trace(double y, double half_chord, std::span<const ViewedObject> objects,
                     std::span<const Crease> creases, PairOrder* order) {
  marks_.clear();
  active_.clear();
  owner_.clear();
  x_.clear();
  boundary_.clear();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Outline& outline = objects[i].outline;
    const auto span = outline.SpanAt(y);
    if (!span) continue;
    const double x0 = std::max(span->x0, -half_chord), x1 = std::min(span->x1, half_chord);
    if (!(x0 < x1)) continue;
    const int id = static_cast<int>(i);
    // An end clipped by the rim is no boundary: the run meets the rim there.
    const Eigen::Vector3d* left = &outline.edge_line(static_cast<std::size_t>(span->edge0));
    const Eigen::Vector3d* right = &outline.edge_line(static_cast<std::size_t>(span->edge1));
    marks_.push_back({x0, id, x0 > -half_chord ? left : nullptr, 1});
    marks_.push_back({x1, id, x1 < half_chord ? right : nullptr, -1});
  }
  for (const Crease& c : creases) {
    if (!((c.a.y() <= y && y < c.b.y()) || (c.b.y() <= y && y < c.a.y()))) continue;
    const double x = LineX(c.line, y);
    if (x > -half_chord && x < half_chord) marks_.push_back({x, -1, &c.line, 0});
  }
  std::sort(marks_.begin(), marks_.end(), [](const Mark& a, const Mark& b) { return a.x < b.x; });
  double at = -half_chord;
  std::size_t group = 0;
  for (std::size_t e = 0; e < marks_.size(); ++e) {
    const Mark& m = marks_[e];
    if (m.x > at + kTiny) {
      Emit(y, at, m.x, group, order);
      at = m.x;
      group = e;
    }
    if (m.kind > 0) {
      active_.push_back(m.object);
    } else if (m.kind < 0) {
      active_.erase(std::find(active_.begin(), active_.end(), m.object));
    }
  }
  Emit(y, at, half_chord, group, order);
  if (owner_.empty()) owner_.push_back(-1);  // a chord too short to hold a piece
}

}  // namespace intentscope::gaze
