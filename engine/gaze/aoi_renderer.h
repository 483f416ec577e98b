#pragma once

// Gaze Areas-Of-Interest with occlusion (SPEC §4, paper §III-B,
// docs/AOI.md).
//
// For a gaze ray from the eye e along unit direction g, the gaze is an
// isotropic Gaussian over directions (σ = 1° by default, gaze_ray_pattern.h).
// The renderer casts one ray through every corner of the pattern's grid of
// G × G cells in the gaze's tangent plane (within 3σ); a ray's first hit among
// ALL scene objects (AOIs and occluders such as the table) owns that corner —
// a depth buffer. A cell whose four corners have one owner gives it its whole
// mass (density × solid angle, precomputed). A cell with two owners is split
// along the boundary: the crossing on each mixed cell side is located by
// bisection (refinement_steps more rays), the boundary between the crossings
// is taken straight (silhouette edges are straight in the gnomonic plane), and
// the mass is shared by the two parts' area × density at their centroids. A
// cell with three or more owners, or a checkerboard of two, is cut into 2 × 2
// sub-cells (five more rays) and each treated the same way, three times at most;
// then a quarter of the mass goes to each corner's owner. Then
//
//   mass(o)           ≈ ∫ over the visible part of o of the gaze density,
//   P(AOI = o | g, e) = mass(o) / Σ_k mass(k),   or 0 for all o when no ray
//                                                  hits an AOI.
//
// The AOI set, in this order (the order of every AOI vector): the scene's
// pickables, then its placeables (each in scene order), then the left
// gripper, then the right gripper (those the scene has). Occluders block but
// are never AOIs. Geometry: each object's oriented bounding box (half extents
// scene::Shape::HalfExtents() about its pose) by default; with
// AoiShapes::kExact, cylinders (and discs) are intersected exactly.
// An object containing the eye is invisible (as with back-face culling).
//
// Poses are per frame: SetPose before Render for every object that moved
// (the held cylinder, the grippers); trial_poses.h does that from a recording.
//
// Cost: no allocation in SetPose/Render (all scratch is sized in the
// constructor). An object is tested only against the rays inside the
// rectangle that bounds its box's projection on the tangent plane. One
// renderer is not thread-safe; use one per worker thread.

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "engine/gaze/gaze_ray_pattern.h"
#include "engine/scene/scene.h"

namespace intentscope::gaze {

enum class AoiShapes {
  kBoundingBoxes,  ///< every object is its oriented bounding box (the paper's choice)
  kExact,          ///< cylinders/discs as true cylinders, boxes as boxes
};

struct AoiOptions {
  double sigma = std::numbers::pi / 180.0;  ///< gaze Gaussian σ, rad (1°)
  int grid_cells = 45;       ///< G: grid cells per side, (G+1)² rays (docs/AOI.md, accuracy)
  int refinement_steps = 6;  ///< bisection steps per mixed cell side (0: midpoints)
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
  /// Throws intentscope::InputError for invalid options (see GaussianRayPattern;
  /// refinement_steps in [0, 20]).
  explicit AoiRenderer(const scene::Scene& scene, AoiOptions options = {});

  const AoiOptions& options() const { return options_; }
  const GaussianRayPattern& pattern() const { return pattern_; }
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
    bool exact_cylinder = false;
    Eigen::Vector3f half_extents = Eigen::Vector3f::Zero();  ///< local bounding box
    float radius = 0.0f;                                     ///< exact cylinder radius
    double bounding_radius = 0.0;                            ///< of the bounding box, m
    int aoi = -1;                                            ///< AOI index or −1
    Eigen::Matrix3d world_from_object_rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
  };
  /// An object that may be hit this frame, in its local frame.
  struct Candidate {
    std::int32_t object = 0;
    Eigen::Vector3f origin;  ///< eye, object-local
    Eigen::Matrix3f basis;   ///< object_from_tangent-frame rotation
    /// Grid corners [r0, r1] × [c0, c1] inside the projected bounding box
    /// (tangent-plane rectangle [x0, x1] × [y0, y1]); empty when r0 > r1.
    int r0 = 0, r1 = -1, c0 = 0, c1 = -1;
    double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  };

  void Cast(const Candidate& candidate, std::size_t first, std::size_t last);
  /// Scene index of the first object hit through tangent-plane point p, or −1.
  std::int32_t CastOne(const Eigen::Vector2d& p) const;
  /// Boundary on the grid edge from corner (r0, c0) to (r1, c1) (one step
  /// right or up) as a fraction of the way, cached per frame.
  double Crossing(int r0, int c0, int r1, int c1);
  /// Fraction along p0 → p1 of the boundary of `base_owner` (owner at p0).
  double Bisect(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, std::int32_t base_owner) const;
  void SplitCell(int row, int col, const std::int32_t (&owner)[4], double mass);
  /// Splits a quad's mass among its owners; (row, col) is its grid cell at
  /// depth 0, (−1, −1) for sub-cells.
  void SplitQuad(const Eigen::Vector2d (&corner)[4], const std::int32_t (&owner)[4], double mass,
                 int depth, int row, int col);
  Eigen::Vector2d SideCrossing(const Eigen::Vector2d (&corner)[4], const std::int32_t (&owner)[4],
                               int k, int row, int col);
  void AddMass(std::int32_t owner, double mass);
  /// Density ratio weight for splitting a cell (planar Gaussian, exact to ~1e-3 within 3σ).
  double RelativeDensity(const Eigen::Vector2d& p) const;

  AoiOptions options_;
  GaussianRayPattern pattern_;
  std::vector<scene::Pose> initial_poses_;
  std::vector<Object> objects_;
  std::vector<std::string> aoi_ids_;
  std::vector<std::size_t> aoi_scene_index_;
  // Per-frame scratch, sized once.
  std::vector<float> depth_;          ///< per ray: distance to the nearest hit so far, m
  std::vector<std::int32_t> owner_;   ///< per ray: scene index of that hit, or −1
  std::vector<Candidate> candidates_;
  std::vector<double> object_mass_;  ///< per object
  double miss_ = 0.0;
  double inv_two_sigma2_ = 0.0;
  std::vector<float> crossing_;      ///< per grid edge: cached crossing, or −1
  std::vector<double> mass_;
  std::vector<double> probability_;
};

}  // namespace intentscope::gaze
