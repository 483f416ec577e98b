#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <QVector3D>

#include "engine/common/hand.h"
#include "engine/features/feature_table.h"
#include "engine/gaze/aoi_renderer.h"
#include "engine/study/study.h"
#include "widgets/sceneview/scene_overlay.h"

namespace intentscope::widgets {

/// Both hands' raw feature rows of one trial (GS, AOI, TPA; docs/FORMAT.md
/// "Feature CSV") and the TPA geometry behind them, so that the timelines and
/// the 3D view show exactly what `intentscope-cli features` writes and the
/// models score. The rows come from the engine's per-frame step
/// (features::FrameFeatures, the code behind features::FeatureExtractor and
/// the CLI) with its default options but the AOI geometry asked for (an
/// intention model's, IntentionModel::aoi_shapes); this class only records them, plus,
/// per frame and hand, the spline to every target and the Kalman-predicted
/// hand path that the step's TPA extractor used.
///
/// Computed once per trial, off the GUI thread (TrialAnalysisCache), so that
/// seeking is a lookup. Immutable once computed.
class TrialFeatures {
 public:
  /// Runs the step over every frame of `trial`, recorded at `frame_rate` Hz
  /// (study::Study::frame_rate). Returns nothing if `cancel`
  /// (may be null) becomes true meanwhile. Throws intentscope::InputError for
  /// streams that are not FrameCount() long and what the step throws
  /// (non-finite input, time not increasing).
  static std::optional<TrialFeatures> compute(const scene::Scene& scene, double frame_rate, const study::Trial& trial,
                                              const std::atomic<bool>* cancel = nullptr,
                                              gaze::AoiShapes shapes = gaze::AoiShapes::kBoundingBoxes);

  const std::string& trialId() const { return m_trialId; }
  gaze::AoiShapes aoiShapes() const { return m_aoiShapes; }
  const features::FeatureColumns& columns() const { return m_columns; }
  std::size_t frameCount() const { return static_cast<std::size_t>(m_rows[0].rows()); }
  /// frames × columns().size(): row f is `hand`'s raw feature row at frame f,
  /// the rows `intentscope-cli features --hand left|right` writes.
  const Eigen::MatrixXd& rows(Hand hand) const { return m_rows[Index(hand)]; }

  /// The AOI with the highest P(AOI) at `frame` (scene index and value), or
  /// nothing when every AOI is 0. The AOI columns are the same for both hands.
  std::optional<AoiHighlight> aoiWinnerAt(std::size_t frame) const;
  /// `hand`'s motion overlay at `frame`: every target's spline with its TPA
  /// and the predicted hand path along the horizon of the target with the
  /// highest TPA. Empty where the extractor had no prediction.
  MotionOverlay overlayAt(Hand hand, std::size_t frame) const;

 private:
  static constexpr std::size_t kPoints = 9;  ///< the hand's position + the 8 samples of SPEC §5

  /// One hand's geometry, frame-major.
  struct Geometry {
    std::vector<std::string> targetIds;  ///< the TPA extractor's targets
    std::vector<int> tpaColumn;          ///< per target: its column in rows()
    std::vector<char> hasPrediction;     ///< per frame
    std::vector<char> pathValid;         ///< frames × targets
    std::vector<QVector3D> splines;      ///< frames × targets × kPoints
    std::vector<QVector3D> handPaths;    ///< frames × kPoints
  };

  TrialFeatures(std::string trialId, features::FeatureColumns columns, gaze::AoiShapes shapes)
      : m_trialId(std::move(trialId)), m_columns(std::move(columns)), m_aoiShapes(shapes) {}

  std::string m_trialId;
  features::FeatureColumns m_columns;
  gaze::AoiShapes m_aoiShapes;
  std::array<Eigen::MatrixXd, 2> m_rows;
  std::array<Geometry, 2> m_geometry;
  std::vector<std::optional<std::size_t>> m_aoiSceneIndex;  ///< per AOI column
};

}  // namespace intentscope::widgets
