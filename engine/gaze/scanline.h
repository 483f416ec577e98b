#pragma once

// First-hit owners along one horizontal line of the gaze's tangent plane
// (docs/AOI.md "Integration"): the fan of rays through y = const, cut into
// runs of rays that hit the same object first.
//
// The owner can only change where an outline starts or ends or where a
// crease (two interpenetrating surfaces meeting) crosses the line; between
// those places a ray through the middle decides. Two disjoint convex
// objects are in the same depth order along every ray that hits both, so
// that order is cast once per pair and frame (PairOrder); pairs marked mixed
// (interpenetrating) are compared ray by ray.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "engine/gaze/viewed_object.h"

namespace intentscope::gaze {

/// Depth order of pairs of viewed objects for one frame.
class PairOrder {
 public:
  explicit PairOrder(std::size_t max_objects);
  /// Forgets all pairs; `objects` are this frame's, indexed as in Front.
  void Reset(std::span<const ViewedObject> objects);
  void MarkMixed(int i, int j);
  /// Index (i or j) of the object hit first by the ray through (x, y), a
  /// point both outlines cover; ties go to the lower index.
  int Front(int i, int j, double x, double y);

 private:
  enum : std::int8_t { kUnknown = 0, kFirst, kSecond, kMixed };
  std::int8_t& state(int i, int j) { return state_[static_cast<std::size_t>(i) * n_ + static_cast<std::size_t>(j)]; }

  std::span<const ViewedObject> objects_;
  std::size_t n_ = 0;
  std::vector<std::int8_t> state_;
};

class Scanline {
 public:
  /// Room for `max_objects` outlines and `max_creases` creases per line.
  Scanline(std::size_t max_objects, std::size_t max_creases);

  /// Owners along height y over the cap's chord [−c, c]: run k is owned by
  /// viewed object owner(k) (−1: nothing hit); between runs k and k + 1 the
  /// owner changes at x(k) on the line boundary(k) (w·(x, y, 1) = 0).
  void Trace(double y, double half_chord, std::span<const ViewedObject> objects, std::span<const Crease> creases,
             PairOrder* order);

  std::size_t run_count() const { return owner_.size(); }
  int owner(std::size_t k) const { return owner_[k]; }
  double x(std::size_t k) const { return x_[k]; }
  const Eigen::Vector3d& boundary(std::size_t k) const { return boundary_[k]; }

 private:
  struct Mark {
    double x;
    int object;  ///< viewed index, −1 for a crease
    const Eigen::Vector3d* line;
    int kind;  ///< +1 outline starts, −1 outline ends, 0 crease
  };
  int FrontOf(double x, double y, PairOrder* order) const;
  void Emit(double y, double x0, double x1, std::size_t group, PairOrder* order);

  std::vector<Mark> marks_;
  std::vector<int> active_;
  std::vector<int> owner_;
  std::vector<double> x_;
  std::vector<Eigen::Vector3d> boundary_;
};

}  // namespace intentscope::gaze
