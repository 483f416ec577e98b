#pragma once

// Gaze Areas-Of-Interest with occlusion (SPEC §4, paper §III-B,
// docs/AOI.md).
//
// For a gaze from the eye e along unit direction g, the gaze is an isotropic
// Gaussian over directions (σ = 1° by default) restricted to the cap θ ≤ 3σ
// (gaussian_cap.h). Every ray of the cap belongs to the first surface it
// hits among ALL scene objects (AOIs and occluders such as the table) — a
// depth buffer — and
//
//   mass(o)           = ∫ over the rays whose first hit is o of the density,
//   P(AOI = o | g, e) = mass(o) / Σ_k mass(k),   or 0 for all o when no ray
//                                                  hits an AOI.
//
// The integral is exact rather than sampled (docs/AOI.md "Integration"). On
// the gaze's gnomonic tangent plane every object covers a convex outline
// (outline.h); where two objects interpenetrate (a held cylinder and its
// gripper) the front one changes along creases, straight too
// (viewed_object.h). Between the heights where the pattern of owners along
// a horizontal line can change — corners and crossings of outline edges and
// creases, and their crossings with the cap's rim — each owner's region is
// bounded by straight lines from bottom to top, and the owners along the
// middle line are the first hits of one ray per overlap (scanline.h). By
// Green's theorem each owner's mass is then a sum of edge integrals
// (GaussianCap::SegmentMass, ArcMass). Nothing depends on a ray count:
// `quadrature_steps` only sets the Gauss–Legendre step of the edge
// integrals (error ≈ 1e-9 at the default).
//
// The AOI set, in this order (the order of every AOI vector): the scene's
// pickables, then its placeables (each in scene order), then the left
// gripper, then the right gripper (those the scene has). Occluders block but
// are never AOIs. Geometry: each object's oriented bounding box (half extents
// scene::Shape::HalfExtents() about its pose) by default; with
// AoiShapes::kExact, cylinders (and discs) are 128-sided prisms, whose
// outline is within 1.5e-4 of the radius of the true cylinder's.
// An object containing the eye is invisible (as with back-face culling).
//
// Poses are per frame: SetPose before Render for every object that moved
// (the held cylinder, the grippers); trial_poses.h does that from a recording.
//
// Cost: ≈ 4 µs per frame for the paper's scene (docs/PERFORMANCE.md, "AOI");
// exact shapes ≈ 10 × that (recorded frames of the demo). No allocation in
// SetPose/Render (scratch is sized in the constructor for up to
// kReservedCreaseShapes pairs of interpenetrating objects). One renderer is not thread-safe; use one per
// worker thread.

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "engine/gaze/convex_shape.h"
#include "engine/gaze/gaussian_cap.h"
#include "engine/gaze/scanline.h"
#include "engine/gaze/viewed_object.h"
#include "engine/scene/scene.h"

namespace intentscope::gaze {

enum class AoiShapes {
  kBoundingBoxes,  ///< every object is its oriented bounding box (the paper's choice)
  kExact,          ///< cylinders/discs as 128-sided prisms, boxes as boxes
};

inline constexpr AoiShapes kAllAoiShapes[] = {AoiShapes::kBoundingBoxes, AoiShapes::kExact};

/// "boxes" / "exact" (the CLI's --aoi-shapes, report.json's aoi_shapes).
std::string_view ToString(AoiShapes shapes);
std::optional<AoiShapes> ParseAoiShapes(std::string_view text);

struct AoiOptions {
  double sigma = std::numbers::pi / 180.0;  ///< gaze Gaussian σ, rad (1°)
  int quadrature_steps = 12;                ///< Gauss–Legendre steps per cap diameter (docs/AOI.md, accuracy)
  AoiShapes shapes = AoiShapes::kBoundingBoxes;
};

/// One frame's result: views into the renderer's storage, valid until the
/// next Render call. Masses are fractions of the whole gaze Gaussian.
struct AoiFrame {
  std::span<const double> probability;  ///< P(AOI = o), size aoi_count(); sums to 1 or all 0
  std::span<const double> mass;         ///< un-normalized visible mass per AOI
  double occluder_mass = 0.0;           ///< mass whose first hit is an occluder
  double miss_mass = 0.0;               ///< mass (within 3σ) that hits nothing
};

class AoiRenderer {
 public:
  /// Throws intentscope::InputError for invalid options (see GaussianCap).
  explicit AoiRenderer(const scene::Scene& scene, AoiOptions options = {});

  const AoiOptions& options() const { return options_; }
  const GaussianCap& cap() const { return cap_; }
  std::size_t aoi_count() const { return aoi_ids_.size(); }
  /// Scene ids of the AOIs, in AOI order (see above).
  const std::vector<std::string>& aoi_ids() const { return aoi_ids_; }
  /// Scene index of AOI k.
  std::size_t aoi_scene_index(std::size_t k) const { return aoi_scene_index_.at(k); }
  /// AOI index of a scene object id, if that object is an AOI.
  std::optional<std::size_t> AoiIndexOf(std::string_view id) const;
  std::size_t object_count() const { return objects_.size(); }

  /// Sets object `scene_index`'s current pose (world_from_object); it holds
  /// until changed. Precondition (asserted): scene_index < object_count().
  void SetPose(std::size_t scene_index, const scene::Pose& pose);
  /// Restores every object to its initial pose from the scene.
  void ResetPoses();

  /// Renders one frame for an eye at `eye` (world, m) looking along `gaze`
  /// (world, any positive length; normalized here). Throws
  /// intentscope::InputError when either is non-finite or `gaze` is zero.
  AoiFrame Render(const Eigen::Vector3d& eye, const Eigen::Vector3d& gaze);

 private:
  struct Object {
    ConvexShape shape;
    Eigen::Vector3d box_half_extents = Eigen::Vector3d::Zero();  ///< of `shape`
    double bounding_radius = 0.0;                                ///< of `shape`, m
    int aoi = -1;                                                ///< AOI index or −1
    Eigen::Matrix3d world_from_object_rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
  };
  /// Owners along one height: positions of the owner changes and the owners
  /// (viewed index or −1) of the runs between them.
  struct Partition {
    std::vector<double> x;
    std::vector<int> owner;
  };
  /// Outline edges and creases near the cap; `group` is the viewed object
  /// (−1: a crease).
  struct Segment {
    Eigen::Vector2d a, b, lo, hi;
    int group;
  };

  void View(const Eigen::Vector3d& eye, const Eigen::Vector3d& g, const Eigen::Matrix3d& frame);
  void FindCreases();
  void CollectEvents();
  void AddEvents(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  void AddCrossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d);
  void Strip(double y0, double y1, int depth);
  /// A height strictly inside (y0, y1) where two of the strip's boundaries
  /// cross, which the events should have excluded (a safety net).
  std::optional<double> Crossing(double y0, double y1) const;
  void Accumulate(double y0, double y1);
  void Mismatch(const Partition& below, const Partition& above, double y);
  double HalfChord(double y) const;
  void AddMass(int owner, double mass) { mass_by_viewed_[static_cast<std::size_t>(owner + 1)] += mass; }

  AoiOptions options_;
  GaussianCap cap_;
  std::vector<scene::Pose> initial_poses_;
  std::vector<Object> objects_;
  std::vector<std::string> aoi_ids_;
  std::vector<std::size_t> aoi_scene_index_;
  // Per-frame scratch, sized once.
  std::vector<ViewedObject> viewed_;
  std::size_t viewed_count_ = 0;
  std::vector<Eigen::Vector3d> tangent_vertices_;
  std::vector<Crease> creases_;
  CreaseScratch clip_;
  PairOrder order_;
  Scanline scanline_;
  std::vector<Segment> segments_;
  std::vector<double> events_;
  std::vector<double> x0_, x1_;  ///< the current strip's boundaries at its bottom and top
  Partition below_, above_;
  std::vector<double> mass_by_viewed_;  ///< [0]: nothing hit, [1 + i]: viewed object i
  std::vector<double> object_mass_;
  std::vector<double> mass_;
  std::vector<double> probability_;
};

}  // namespace intentscope::gaze
