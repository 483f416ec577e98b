#pragma once

// What the 3D view draws on top of the recording at the current frame. The
// values come from the engine (feature table, motion extractor); the view only
// draws them.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <QVector3D>

namespace intentscope::widgets {

/// The winning AOI at the current frame: scene object index and P(AOI).
struct AoiHighlight {
  std::size_t sceneIndex = 0;
  double probability = 0.0;
};

/// One target's predicted trajectory (the Hobby spline of SPEC §5) and its TPA.
struct TargetPath {
  std::string targetId;
  std::vector<QVector3D> points;  ///< world, m, from the hand to the approach point
  double tpa = 0.0;               ///< in [0, 1]; the ribbon's width is proportional to it
};

/// The motion features' geometry at the current frame for the acting hand.
struct MotionOverlay {
  std::vector<QVector3D> predictedHand;  ///< Kalman prediction, world, m, from now on
  std::vector<TargetPath> targets;
  bool empty() const { return predictedHand.empty() && targets.empty(); }
};

}  // namespace intentscope::widgets
