#include "widgets/labeling/segment_track.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <QContextMenuEvent>
#include <QLocale>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include "widgets/labeling/label_document.h"
#include "widgets/playback/trial_time.h"
#include "widgets/timeline/segment_colors.h"
#include "widgets/timeline/timeline_plot.h"

namespace intentscope::widgets {
namespace {

constexpr int kTopMargin = 2;
constexpr int kEdgePixels = 5;  // a press this close to a boundary drags it
constexpr int kDragPixels = 2;  // a press that moves less is a click

bool sameSegment(const study::Segment& a, const study::Segment& b) {
  return a.hand == b.hand && a.phase == b.phase && a.target == b.target && a.start == b.start && a.end == b.end;
}

QString snapName(study::SnapKind kind) {
  switch (kind) {
    case study::SnapKind::kFrame:
      return SegmentTrack::tr("frame");
    case study::SnapKind::kTriggerPress:
      return SegmentTrack::tr("trigger press");
    case study::SnapKind::kTriggerRelease:
      return SegmentTrack::tr("trigger release");
    case study::SnapKind::kGazeOnTarget:
      return SegmentTrack::tr("gaze on target");
  }
  return {};
}

QString phaseName(study::Phase phase) {
  return phase == study::Phase::kPick ? SegmentTrack::tr("pick") : SegmentTrack::tr("place");
}

}  // namespace

SegmentTrack::SegmentTrack(LabelDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_targetMenu(new QMenu(this)) {
  m_targetMenu->setObjectName("targetMenu");
  setFocusPolicy(Qt::ClickFocus);
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setToolTip(
      tr("Labeled segments: drag a boundary or a segment, drag on an empty stretch to create one "
         "(hold Shift to snap to frames only); right click for the edits"));
  connect(m_document, &LabelDocument::changed, this, [this](const QString& trialId) {
    if (m_trial != nullptr && (trialId.isEmpty() || trialId.toStdString() == m_trial->info.id)) reload();
  });
}

void SegmentTrack::alignWith(TimelinePlot* plot) {
  if (m_plot) m_plot->disconnect(this);
  m_plot = plot;
  if (plot != nullptr) connect(plot, &TimelinePlot::plotAreaChanged, this, qOverload<>(&QWidget::update));
  update();
}

void SegmentTrack::setTrial(const study::Trial* trial) {
  if (trial == m_trial) return;
  cancel();
  m_trial = trial;
  m_featureColumns = nullptr;
  m_featureRows = nullptr;
  m_selected.reset();
  reload();
  emit selectionChanged();
}

void SegmentTrack::setFeatures(const std::string& trialId, const features::FeatureColumns* columns,
                               const Eigen::MatrixXd* rows) {
  const bool current = columns != nullptr && rows != nullptr && m_trial != nullptr && trialId == m_trial->info.id;
  m_featureColumns = current ? columns : nullptr;
  m_featureRows = current ? rows : nullptr;
}

void SegmentTrack::setCursorTime(double seconds) {
  if (seconds == m_cursor) return;
  const int oldX = xOfTime(m_cursor), newX = xOfTime(seconds);
  m_cursor = seconds;
  update(QRect(std::min(oldX, newX) - 2, 0, std::abs(newX - oldX) + 5, height()));
}

void SegmentTrack::setCurrentHand(Hand hand) {
  if (m_selected) return;  // the selection's lane wins
  m_hand = hand;
}

void SegmentTrack::reload() {
  m_segments = m_trial != nullptr ? m_document->trialSegments(QString::fromStdString(m_trial->info.id))
                                  : std::vector<study::Segment>{};
  if (m_selected && *m_selected >= m_segments.size()) m_selected.reset();
  update();
}

// ---- geometry --------------------------------------------------------------

std::pair<double, double> SegmentTrack::axisPixels() const {
  if (!m_plot) return {40.0, std::max(41.0, width() - 10.0)};
  const QRectF area = m_plot->plotAreaInViewport();
  const QPointF left = mapFrom(window(), m_plot->viewport()->mapTo(window(), area.topLeft()));
  const QPointF right = mapFrom(window(), m_plot->viewport()->mapTo(window(), area.topRight()));
  return {left.x(), std::max(left.x() + 1.0, right.x())};
}

int SegmentTrack::xOfTime(double seconds) const {
  const auto [left, right] = axisPixels();
  const double t0 = m_trial != nullptr ? trialStart(*m_trial) : 0.0;
  const double t1 = m_trial != nullptr ? trialEnd(*m_trial) : 1.0;
  const double span = t1 > t0 ? t1 - t0 : 1.0;
  return static_cast<int>(std::lround(left + (seconds - t0) / span * (right - left)));
}

double SegmentTrack::timeAtX(double x) const {
  const auto [left, right] = axisPixels();
  const double t0 = m_trial != nullptr ? trialStart(*m_trial) : 0.0;
  const double t1 = m_trial != nullptr ? trialEnd(*m_trial) : 1.0;
  return t0 + (x - left) / (right - left) * (t1 - t0);
}

int SegmentTrack::laneTop(Hand hand) const { return kTopMargin + (hand == Hand::kLeft ? 0 : kLaneHeight); }

std::optional<Hand> SegmentTrack::laneAt(int y) const {
  if (y >= laneTop(Hand::kLeft) && y < laneTop(Hand::kLeft) + kLaneHeight) return Hand::kLeft;
  if (y >= laneTop(Hand::kRight) && y < laneTop(Hand::kRight) + kLaneHeight) return Hand::kRight;
  return std::nullopt;
}

QRect SegmentTrack::segmentRect(std::size_t index) const {
  const bool dragged = m_drag.mode != DragMode::kNone && m_drag.mode != DragMode::kCreate && m_drag.index == index;
  const study::Segment& s = dragged ? m_drag.preview : m_segments.at(index);
  const int x0 = xOfTime(s.start), x1 = xOfTime(s.end);
  return QRect(x0, laneTop(s.hand) + 2, std::max(1, x1 - x0), kLaneHeight - 4);
}

QSize SegmentTrack::sizeHint() const { return {400, 2 * kLaneHeight + 2 * kTopMargin}; }
QSize SegmentTrack::minimumSizeHint() const { return {100, 2 * kLaneHeight + 2 * kTopMargin}; }

std::optional<study::SnapPoint> SegmentTrack::activeSnap() const {
  return m_drag.mode != DragMode::kNone && m_drag.moved ? m_drag.snap : std::nullopt;
}

// ---- snapping and new segments ---------------------------------------------

study::SnapPoint SegmentTrack::snapped(double t, const study::Segment& segment, bool events) const {
  std::vector<study::SnapPoint> points;
  if (events) {
    points = study::TriggerSnapPoints(*m_trial, segment.hand);
    if (m_featureColumns != nullptr) {
      const auto& ids = m_featureColumns->aoi_ids();
      const auto it = std::find(ids.begin(), ids.end(), segment.target);
      if (it != ids.end()) {
        const Eigen::MatrixXd& rows = *m_featureRows;
        const int column = m_featureColumns->aoi_begin() + static_cast<int>(it - ids.begin());
        const std::span<const double> aoi(rows.col(column).data(), static_cast<std::size_t>(rows.rows()));
        if (const auto gaze = study::GazeOnTargetPoint(*m_trial, aoi)) points.push_back(*gaze);
      }
    }
  }
  const auto [left, right] = axisPixels();
  const double secondsPerPixel = (trialEnd(*m_trial) - trialStart(*m_trial)) / std::max(1.0, right - left);
  return study::Snap(*m_trial, t, points, kSnapPixels * secondsPerPixel);
}

study::Segment SegmentTrack::newSegment(Hand hand, double start, double end) const {
  // After a pick of the same hand comes its place; otherwise a pick. The
  // target is the trial's instructed one when it fits (relabel with T).
  const study::Segment* previous = nullptr;
  for (const study::Segment& s : m_segments)
    if (s.hand == hand && s.end <= start + 1e-6 && (previous == nullptr || s.end > previous->end)) previous = &s;
  study::Segment s;
  s.trial = m_trial->info.id;
  s.hand = hand;
  s.phase = previous != nullptr && previous->phase == study::Phase::kPick ? study::Phase::kPlace : study::Phase::kPick;
  s.start = start;
  s.end = end;
  const scene::Scene& scene = m_document->study()->scene;
  const std::string& instructed =
      s.phase == study::Phase::kPick ? m_trial->info.pick_target : m_trial->info.place_target;
  if (study::IsValidTarget(scene, instructed, hand, s.phase)) {
    s.target = instructed;
  } else if (const auto candidates = study::TargetCandidates(scene, hand, s.phase); !candidates.empty()) {
    s.target = candidates.front();
  }
  return s;
}

// ---- edits -----------------------------------------------------------------

bool SegmentTrack::commit(const std::optional<std::vector<study::Segment>>& result, const study::Segment& select,
                          const QString& text) {
  if (!result) {
    emit editRefused(tr("%1: not possible here").arg(text));
    return false;
  }
  if (const auto why = m_document->edit(QString::fromStdString(m_trial->info.id), *result, text)) {
    emit editRefused(tr("%1 refused: %2").arg(text, *why));
    return false;
  }
  // The document's changed signal has reloaded the segments.
  const auto it = std::find_if(m_segments.begin(), m_segments.end(),
                               [&](const study::Segment& s) { return sameSegment(s, select); });
  this->select(it != m_segments.end() ? std::optional<std::size_t>(it - m_segments.begin()) : std::nullopt);
  return true;
}

bool SegmentTrack::requireSelection() {
  if (m_trial != nullptr && m_selected) return true;
  emit editRefused(tr("Select a segment first (click it, or Tab)"));
  return false;
}

void SegmentTrack::select(std::optional<std::size_t> index) {
  m_selected = index;
  if (index) m_hand = m_segments[*index].hand;
  update();
  emit selectionChanged();
}

std::vector<std::size_t> SegmentTrack::timeOrder() const {
  std::vector<std::size_t> order(m_segments.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const study::Segment &x = m_segments[a], &y = m_segments[b];
    return x.start != y.start ? x.start < y.start : x.hand < y.hand;
  });
  return order;
}

void SegmentTrack::selectNext() {
  if (m_segments.empty()) return;
  const std::vector<std::size_t> order = timeOrder();
  const auto at = m_selected ? std::find(order.begin(), order.end(), *m_selected) : order.end();
  select(at == order.end() || at + 1 == order.end() ? order.front() : *(at + 1));
}

void SegmentTrack::selectPrevious() {
  if (m_segments.empty()) return;
  const std::vector<std::size_t> order = timeOrder();
  const auto at = m_selected ? std::find(order.begin(), order.end(), *m_selected) : order.end();
  select(at == order.end() || at == order.begin() ? order.back() : *(at - 1));
}

void SegmentTrack::deleteSelected() {
  if (!requireSelection()) return;
  if (commit(study::DeleteSegment(m_segments, *m_selected), {}, tr("Delete segment"))) select(std::nullopt);
}

void SegmentTrack::splitAtCursor() {
  if (!requireSelection()) return;
  const double t = study::NearestFrameTime(*m_trial, m_cursor);
  const study::Segment& s = m_segments[*m_selected];
  if (!(t > s.start && t < s.end)) {
    emit editRefused(
        tr("Split refused: the cursor (%1 s) is not inside the selected segment").arg(QLocale().toString(t, 'f', 3)));
    return;
  }
  study::Segment first = s;
  first.end = t;
  commit(study::SplitSegment(m_segments, *m_selected, t), first, tr("Split segment"));
}

void SegmentTrack::mergeSelected() {
  if (!requireSelection()) return;
  const auto result = study::MergeSegment(m_segments, *m_selected);
  if (!result) {
    emit editRefused(tr("Merge refused: the selected segment's hand has no other segment"));
    return;
  }
  const study::Segment& s = m_segments[*m_selected];
  const auto merged = std::find_if(result->begin(), result->end(), [&](const study::Segment& r) {
    return r.hand == s.hand && r.phase == s.phase && r.target == s.target && r.start <= s.start && r.end >= s.end;
  });
  commit(result, *merged, tr("Merge segments"));
}

void SegmentTrack::togglePhase() {
  if (!requireSelection()) return;
  study::Segment s = m_segments[*m_selected];
  s.phase = s.phase == study::Phase::kPick ? study::Phase::kPlace : study::Phase::kPick;
  commit(study::TogglePhase(m_segments, *m_selected), s, tr("Change phase"));
}

void SegmentTrack::swapHand() {
  if (!requireSelection()) return;
  study::Segment s = m_segments[*m_selected];
  s.hand = Other(s.hand);
  commit(study::SwapHand(m_segments, *m_selected), s, tr("Move segment to the other hand"));
}

void SegmentTrack::setTarget(const QString& objectId) {
  if (!requireSelection()) return;
  study::Segment s = m_segments[*m_selected];
  s.target = objectId.toStdString();
  commit(study::SetTarget(m_segments, *m_selected, s.target), s, tr("Change target"));
}

void SegmentTrack::chooseTarget() {
  if (!requireSelection()) return;
  const study::Segment& s = m_segments[*m_selected];
  const scene::Scene& scene = m_document->study()->scene;
  m_targetMenu->clear();
  m_targetMenu->setTitle(tr("Target of the %1").arg(phaseName(s.phase)));
  for (const std::string& id : study::TargetCandidates(scene, s.hand, s.phase)) {
    const scene::SceneObject& object = scene.object(*scene.IndexOf(id));
    QPixmap swatch(12, 12);
    const QColor colour(QString::fromStdString(object.color));
    swatch.fill(colour.isValid() ? colour : QColor(Qt::gray));
    QAction* action = m_targetMenu->addAction(QIcon(swatch), QString::fromStdString(id));
    action->setCheckable(true);
    action->setChecked(id == s.target);
    action->setData(QString::fromStdString(id));
    connect(action, &QAction::triggered, this, [this, id] { setTarget(QString::fromStdString(id)); });
    if (id == s.target) m_targetMenu->setActiveAction(action);
  }
  m_targetMenu->popup(mapToGlobal(segmentRect(*m_selected).bottomLeft()));
}

void SegmentTrack::markIn() {
  if (m_trial == nullptr) return;
  m_markIn = study::NearestFrameTime(*m_trial, m_cursor);
  update();
}

void SegmentTrack::markOut() {
  if (m_trial == nullptr) return;
  if (!m_markIn) {
    emit editRefused(tr("Mark the start with I first"));
    return;
  }
  const double t = study::NearestFrameTime(*m_trial, m_cursor);
  const double start = std::min(*m_markIn, t), end = std::max(*m_markIn, t);
  const Hand hand = m_selected ? m_segments[*m_selected].hand : m_hand;
  m_markIn.reset();
  update();
  const study::Segment s = newSegment(hand, start, end);
  std::vector<study::Segment> result = m_segments;
  result.push_back(s);
  commit(result, s, tr("Create segment"));
}

void SegmentTrack::setStartToCursor() {
  if (!requireSelection()) return;
  study::Segment s = m_segments[*m_selected];
  s.start = study::NearestFrameTime(*m_trial, m_cursor);
  commit(study::SetBounds(m_segments, *m_selected, s.start, s.end), s, tr("Move boundary"));
}

void SegmentTrack::setEndToCursor() {
  if (!requireSelection()) return;
  study::Segment s = m_segments[*m_selected];
  s.end = study::NearestFrameTime(*m_trial, m_cursor);
  commit(study::SetBounds(m_segments, *m_selected, s.start, s.end), s, tr("Move boundary"));
}

void SegmentTrack::moveToCursor() {
  if (!requireSelection()) return;
  const auto result = study::MoveSegmentTo(*m_trial, m_segments, *m_selected, m_cursor);
  commit(result, result ? (*result)[*m_selected] : m_segments[*m_selected], tr("Move segment"));
}

void SegmentTrack::nudge(int frames) {
  if (!requireSelection()) return;
  const auto result = study::ShiftSegment(*m_trial, m_segments, *m_selected, frames);
  if (!result) return;  // a trial of one frame: nothing to move along
  commit(result, (*result)[*m_selected], tr("Move segment"));
}

void SegmentTrack::cancel() {
  const bool had = m_drag.mode != DragMode::kNone || m_markIn;
  m_drag = {};
  m_markIn.reset();
  if (had) update();
}

// ---- mouse -------------------------------------------------------------------

std::optional<std::size_t> SegmentTrack::hit(QPoint pos, DragMode* mode) const {
  const auto lane = laneAt(pos.y());
  if (!lane) return std::nullopt;
  // The nearest boundary within kEdgePixels wins (touching segments share
  // one: the side of the press decides); else the segment under the press.
  std::optional<std::size_t> best;
  int bestScore = 2 * kEdgePixels + 2;  // 2 × distance, +1 when the press is outside the segment
  for (std::size_t i = 0; i < m_segments.size(); ++i) {
    if (m_segments[i].hand != *lane) continue;
    const QRect r = segmentRect(i);
    const int x0 = r.left(), x1 = r.left() + r.width();
    const int outside = pos.x() >= x0 && pos.x() <= x1 ? 0 : 1;
    for (const auto& [edge, edgeMode] : {std::pair{x0, DragMode::kStart}, std::pair{x1, DragMode::kEnd}}) {
      const int distance = std::abs(pos.x() - edge);
      if (distance <= kEdgePixels && 2 * distance + outside < bestScore) {
        best = i;
        bestScore = 2 * distance + outside;
        *mode = edgeMode;
      }
    }
  }
  if (best) return best;
  for (std::size_t i = 0; i < m_segments.size(); ++i)
    if (m_segments[i].hand == *lane && segmentRect(i).adjusted(0, 0, 1, 0).contains(pos)) {
      *mode = DragMode::kMove;
      return i;
    }
  return std::nullopt;
}

void SegmentTrack::mousePressEvent(QMouseEvent* event) {
  if (m_trial == nullptr || event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  const QPoint pos = event->position().toPoint();
  const auto lane = laneAt(pos.y());
  if (!lane) return;
  m_hand = *lane;
  DragMode mode = DragMode::kNone;
  const auto index = hit(pos, &mode);
  m_drag = {};
  m_drag.pressTime = timeAtX(event->position().x());
  if (index) {
    select(index);
    m_drag.mode = mode;
    m_drag.index = *index;
    m_drag.original = m_drag.preview = m_segments[*index];
  } else {
    select(std::nullopt);
    m_drag.mode = DragMode::kCreate;
    const double t = study::NearestFrameTime(*m_trial, m_drag.pressTime);
    m_drag.preview = newSegment(*lane, t, t);
  }
}

void SegmentTrack::updateDrag(QPoint pos, Qt::KeyboardModifiers modifiers) {
  const bool events = !(modifiers & Qt::ShiftModifier);
  const double t = timeAtX(pos.x());
  const double t0 = trialStart(*m_trial), t1 = trialEnd(*m_trial);
  study::Segment& p = m_drag.preview;
  const study::Segment& o = m_drag.original;
  switch (m_drag.mode) {
    case DragMode::kStart: {
      m_drag.snap = snapped(t, o, events);
      p.start = std::clamp(m_drag.snap->time, t0, t1);
      break;
    }
    case DragMode::kEnd: {
      m_drag.snap = snapped(t, o, events);
      p.end = std::clamp(m_drag.snap->time, t0, t1);
      break;
    }
    case DragMode::kMove: {
      // The edge that lands on an event snaps (the nearer one if both do);
      // otherwise the start follows the frame grid. The length is kept.
      const double shift = std::clamp(t - m_drag.pressTime, t0 - o.start, t1 - o.end);
      const study::SnapPoint a = snapped(o.start + shift, o, events);
      const study::SnapPoint b = snapped(o.end + shift, o, events);
      const double da = std::abs(a.time - (o.start + shift)), db = std::abs(b.time - (o.end + shift));
      const bool useEnd = b.kind != study::SnapKind::kFrame && (a.kind == study::SnapKind::kFrame || db < da);
      const double delta = useEnd ? b.time - o.end : a.time - o.start;
      m_drag.snap = useEnd ? b : a;
      p.start = o.start + delta;
      p.end = o.end + delta;
      break;
    }
    case DragMode::kCreate: {
      const study::SnapPoint a = snapped(m_drag.pressTime, p, events);
      m_drag.snap = snapped(t, p, events);
      const study::Segment fresh =
          newSegment(p.hand, std::min(a.time, m_drag.snap->time), std::max(a.time, m_drag.snap->time));
      p = fresh;
      break;
    }
    case DragMode::kNone:
      break;
  }
  update();
}

void SegmentTrack::mouseMoveEvent(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  if (m_drag.mode == DragMode::kNone) {
    DragMode mode = DragMode::kNone;
    const auto index = hit(pos, &mode);
    setCursor(!index ? Qt::ArrowCursor : mode == DragMode::kMove ? Qt::OpenHandCursor : Qt::SizeHorCursor);
    return;
  }
  if (!m_drag.moved && std::abs(pos.x() - xOfTime(m_drag.pressTime)) < kDragPixels) return;
  m_drag.moved = true;
  updateDrag(pos, event->modifiers());
}

void SegmentTrack::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || m_drag.mode == DragMode::kNone) return QWidget::mouseReleaseEvent(event);
  const Drag drag = m_drag;
  m_drag = {};
  update();
  if (!drag.moved) {
    if (drag.mode == DragMode::kCreate) emit seekRequested(drag.pressTime);  // a click on an empty stretch
    return;
  }
  if (drag.mode == DragMode::kCreate) {
    if (drag.preview.end <= drag.preview.start) return;
    std::vector<study::Segment> result = m_segments;
    result.push_back(drag.preview);
    commit(result, drag.preview, tr("Create segment"));
    return;
  }
  if (sameSegment(drag.preview, drag.original)) return;
  commit(study::SetBounds(m_segments, drag.index, drag.preview.start, drag.preview.end), drag.preview,
         drag.mode == DragMode::kMove ? tr("Move segment") : tr("Move boundary"));
}

void SegmentTrack::contextMenuEvent(QContextMenuEvent* event) {
  DragMode mode = DragMode::kNone;
  if (const auto index = hit(event->pos(), &mode)) select(index);
  if (actions().isEmpty()) return;
  QMenu menu(this);
  menu.addActions(actions());
  menu.exec(event->globalPos());
}

void SegmentTrack::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape) {
    cancel();
    select(std::nullopt);
    return;
  }
  QWidget::keyPressEvent(event);
}

// ---- painting --------------------------------------------------------------

void SegmentTrack::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing, false);
  const auto [left, right] = axisPixels();
  const QColor laneColours[2] = {palette().color(QPalette::AlternateBase), palette().color(QPalette::Base)};
  for (Hand hand : kBothHands) {
    const QRectF lane(left, laneTop(hand), right - left, kLaneHeight);
    painter.fillRect(lane, laneColours[Index(hand)]);
    painter.setPen(palette().color(QPalette::WindowText));
    const QRectF label(0, lane.top(), left - 6, kLaneHeight);
    painter.drawText(label, Qt::AlignRight | Qt::AlignVCenter, hand == Hand::kLeft ? tr("left") : tr("right"));
  }
  if (m_trial == nullptr) return;

  QFont font = this->font();
  font.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.85));
  painter.setFont(font);
  const scene::Scene& scene = m_document->study()->scene;
  const auto drawSegment = [&](const study::Segment& s, const QRect& r, bool selected) {
    const QColor phase = segmentColor(s.phase);
    QColor fill = phase;
    fill.setAlpha(selected ? 150 : 90);
    painter.fillRect(r, fill);
    QColor target(Qt::gray);
    if (const auto k = scene.IndexOf(s.target)) {
      const QColor c(QString::fromStdString(scene.object(*k).color));
      if (c.isValid()) target = c;
    }
    painter.fillRect(QRect(r.left(), r.top(), std::min(5, r.width()), r.height()), target);
    painter.setPen(
        QPen(selected ? palette().color(QPalette::Highlight).darker(130) : phase.darker(120), selected ? 2 : 1));
    painter.drawRect(r.adjusted(0, 0, -1, -1));
    painter.setPen(palette().color(QPalette::WindowText));
    const QRect text = r.adjusted(8, 0, -3, 0);
    const QString name = QStringLiteral("%1 %2").arg(phaseName(s.phase), QString::fromStdString(s.target));
    painter.drawText(text, Qt::AlignLeft | Qt::AlignVCenter,
                     painter.fontMetrics().elidedText(name, Qt::ElideRight, text.width()));
  };
  painter.setClipRect(QRectF(left, 0, right - left + 1, height()));
  for (std::size_t i = 0; i < m_segments.size(); ++i) drawSegment(m_segments[i], segmentRect(i), m_selected == i);
  if (m_drag.mode == DragMode::kCreate && m_drag.moved) {
    const study::Segment& p = m_drag.preview;
    drawSegment(
        p,
        QRect(xOfTime(p.start), laneTop(p.hand) + 2, std::max(1, xOfTime(p.end) - xOfTime(p.start)), kLaneHeight - 4),
        true);
  }
  if (m_markIn) {
    const int x = xOfTime(*m_markIn);
    painter.setPen(QPen(QColor(0, 140, 70), 1.5, Qt::DashLine));
    painter.drawLine(x, 0, x, height());
    painter.drawText(QPoint(x + 3, height() - 4), tr("in"));
  }
  if (const auto snap = activeSnap()) {
    const int x = xOfTime(snap->time);
    const QColor colour = snap->kind == study::SnapKind::kFrame ? QColor(120, 120, 120) : QColor(170, 0, 170);
    painter.setPen(QPen(colour, 1.5, Qt::DashLine));
    painter.drawLine(x, 0, x, height());
    if (snap->kind != study::SnapKind::kFrame) {
      const QString name = snapName(snap->kind);
      const int w = painter.fontMetrics().horizontalAdvance(name) + 6;
      const QRect box(x + w + 4 > right ? x - w - 3 : x + 3, 1, w, painter.fontMetrics().height());
      painter.fillRect(box, QColor(255, 255, 255, 220));
      painter.setPen(colour);
      painter.drawText(box, Qt::AlignCenter, name);
    }
  }
  const int cursor = xOfTime(m_cursor);
  painter.setPen(QPen(QColor(220, 30, 30), 1.5));
  painter.drawLine(cursor, 0, cursor, height());
}

}  // namespace intentscope::widgets
