#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <QPointer>
#include <QWidget>

#include "engine/features/feature_table.h"
#include "engine/study/label_edits.h"
#include "engine/study/labels.h"

class QMenu;

namespace intentscope::widgets {

class LabelDocument;
class TimelinePlot;

/// The annotation track of the current trial (issue 19): one lane per hand
/// under the timelines, on their time axis, where the labeled segments are
/// selected, dragged, created and edited. Every edit goes to the
/// LabelDocument as one undoable command; an edit that breaks a label rule
/// is refused (editRefused says which) and changes nothing.
///
/// Mouse: click selects (and picks the lane); drag a boundary or the body to
/// move it; drag on an empty stretch creates a segment; right click opens
/// the edit menu. While dragging, boundaries snap to the frame grid and —
/// unless Shift is held — to the hand's trigger presses and releases and to
/// the first frame the gaze's AOI of the segment's target exceeds 0.5
/// (engine/study/label_edits.h), within kSnapPixels; the snap target is
/// drawn. The document changes once, when the drag ends, so features and
/// scores are untouched until then.
class SegmentTrack : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kLaneHeight = 24;
  static constexpr int kSnapPixels = 8;

  explicit SegmentTrack(LabelDocument* document, QWidget* parent = nullptr);

  /// The plot whose plot area gives the track its time axis (left and right edge).
  void alignWith(TimelinePlot* plot);
  void setTrial(const study::Trial* trial);
  /// The current trial's raw feature rows (either hand's: their AOI columns
  /// are the same) for snapping to the gaze's arrival on a target; null while
  /// computing. Rows of another trial than `trialId` are ignored.
  void setFeatures(const std::string& trialId, const features::FeatureColumns* columns, const Eigen::MatrixXd* rows);
  void setCursorTime(double seconds);
  /// The lane new segments go to when none is selected (the shown hand).
  void setCurrentHand(Hand hand);

  /// The current trial's segments as the track shows them (document order).
  const std::vector<study::Segment>& segments() const { return m_segments; }
  std::optional<std::size_t> selectedIndex() const { return m_selected; }
  Hand currentHand() const { return m_hand; }
  /// Where segment `index` is drawn (its preview while dragged), in widget pixels.
  QRect segmentRect(std::size_t index) const;
  int xOfTime(double seconds) const;
  double timeAtX(double x) const;
  int laneTop(Hand hand) const;
  /// The snap shown while dragging (nothing when not dragging).
  std::optional<study::SnapPoint> activeSnap() const;
  /// Pending mark-in time (markIn without markOut yet).
  std::optional<double> markedIn() const { return m_markIn; }
  QMenu* targetMenu() const { return m_targetMenu; }

 public slots:
  void selectNext();
  void selectPrevious();
  void deleteSelected();
  void splitAtCursor();
  void mergeSelected();
  void togglePhase();
  void swapHand();
  /// Pops up the scene's candidates for the selected segment (in their colours).
  void chooseTarget();
  void setTarget(const QString& objectId);
  /// Marks the cursor as the start, then (markOut) the end of a new segment.
  void markIn();
  void markOut();
  void setStartToCursor();
  void setEndToCursor();
  /// Moves the whole selected segment, its length kept: so that it starts at
  /// the cursor, or by `frames` frames (the keyboard's drag of its body).
  void moveToCursor();
  void nudge(int frames);
  void cancel();

 signals:
  void selectionChanged();
  void editRefused(const QString& why);
  void seekRequested(double seconds);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 private:
  enum class DragMode { kNone, kStart, kEnd, kMove, kCreate };
  struct Drag {
    DragMode mode = DragMode::kNone;
    std::size_t index = 0;
    double pressTime = 0.0;
    study::Segment original;
    study::Segment preview;
    std::optional<study::SnapPoint> snap;
    bool moved = false;
  };

  void reload();
  /// Applies `result` (an edit of the trial's segments) and selects `select` in it.
  bool commit(const std::optional<std::vector<study::Segment>>& result, const study::Segment& select,
              const QString& text);
  bool requireSelection();
  void select(std::optional<std::size_t> index);
  /// Indices of the segments by start time, then hand (Tab's order).
  std::vector<std::size_t> timeOrder() const;
  std::optional<std::size_t> hit(QPoint pos, DragMode* mode) const;
  std::optional<Hand> laneAt(int y) const;
  /// A boundary dragged to `t`: snapped for `segment`'s hand and target.
  study::SnapPoint snapped(double t, const study::Segment& segment, bool events) const;
  study::Segment newSegment(Hand hand, double start, double end) const;
  void updateDrag(QPoint pos, Qt::KeyboardModifiers modifiers);
  std::pair<double, double> axisPixels() const;

  LabelDocument* m_document;
  QPointer<TimelinePlot> m_plot;
  const study::Trial* m_trial = nullptr;
  const features::FeatureColumns* m_featureColumns = nullptr;
  const Eigen::MatrixXd* m_featureRows = nullptr;
  std::vector<study::Segment> m_segments;
  std::optional<std::size_t> m_selected;
  Hand m_hand = Hand::kRight;
  double m_cursor = 0.0;
  std::optional<double> m_markIn;
  Drag m_drag;
  QMenu* m_targetMenu;
};

}  // namespace intentscope::widgets
