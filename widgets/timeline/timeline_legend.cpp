#include "widgets/timeline/timeline_legend.h"

#include <algorithm>

#include <QFontMetrics>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

namespace intentscope::widgets {
namespace {

constexpr int kPad = 4;        // px around the entries
constexpr int kColumnGap = 8;  // px between columns
constexpr int kSample = 24;    // px, the line sample (shows four dashes of a dashed pen)
constexpr int kSampleGap = 4;  // px between sample and label
constexpr double kHiddenAlpha = 0.3;
constexpr int kMinHeight = 110;  // px, TimelinePlot's minimum height

QFont headingFont(const QFont& base) {
  QFont font = base;
  font.setPointSizeF(std::max(7.0, base.pointSizeF() * 0.85));
  font.setBold(true);
  return font;
}

}  // namespace

TimelineLegend::TimelineLegend(TimelinePlot* plot, QWidget* parent) : QWidget(parent), m_plot(plot) {
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Expanding);
  setAutoFillBackground(true);
  setBackgroundRole(QPalette::Base);
  connect(plot, &TimelinePlot::legendChanged, this, &TimelineLegend::refresh);
  refresh();
}

int TimelineLegend::layoutItems(int height, QList<Item>* items) const {
  const QFontMetrics entryMetrics(font()), headingMetrics(headingFont(font()));
  const int rowHeight = std::max(entryMetrics.height(), headingMetrics.height()) + 1;
  // Not yet laid out (height 0): as tall as the smallest plot.
  const int rows = std::max(1, (std::max(height, kMinHeight) - 2 * kPad) / rowHeight);

  // Groups in the order they first appear, each with its entries.
  QStringList groups;
  for (const TimelinePlot::LegendEntry& e : m_entries)
    if (!groups.contains(e.group)) groups.append(e.group);

  items->clear();
  int x = kPad, row = 0, columnWidth = 0;
  qsizetype columnStart = 0;
  const auto closeColumn = [&] {
    for (qsizetype i = columnStart; i < items->size(); ++i) (*items)[i].rect.setWidth(columnWidth);
    x += columnWidth + kColumnGap;
    row = 0;
    columnWidth = 0;
    columnStart = items->size();
  };
  const auto place = [&](int entry, const QString& text, int width) {
    if (row >= rows) closeColumn();
    items->append({entry, text, QRect(x, kPad + row * rowHeight, width, rowHeight)});
    columnWidth = std::max(columnWidth, width);
    ++row;
  };
  for (const QString& group : groups) {
    int count = 0;
    for (const TimelinePlot::LegendEntry& e : m_entries) count += e.group == group;
    const int needed = count + (group.isEmpty() ? 0 : 1);
    if (row > 0 && row + needed > rows) closeColumn();
    if (!group.isEmpty()) place(-1, group, headingMetrics.horizontalAdvance(group));
    for (qsizetype i = 0; i < m_entries.size(); ++i) {
      if (m_entries[i].group != group) continue;
      place(static_cast<int>(i), m_entries[i].text,
            kSample + kSampleGap + entryMetrics.horizontalAdvance(m_entries[i].text));
    }
  }
  const int width = x + columnWidth + kPad;
  closeColumn();
  return items->isEmpty() ? 2 * kPad : width;
}

int TimelineLegend::requiredWidth(int height) const {
  QList<Item> items;
  return layoutItems(height, &items);
}

QSize TimelineLegend::sizeHint() const { return QSize(requiredWidth(height()), kMinHeight); }

QSize TimelineLegend::minimumSizeHint() const { return QSize(0, 0); }

void TimelineLegend::refresh() {
  m_entries = m_plot->legendEntries();
  layoutItems(height(), &m_items);
  m_entryRects.clear();
  m_entryRects.resize(m_entries.size());
  for (const Item& item : m_items)
    if (item.entry >= 0) m_entryRects[item.entry] = item.rect;
  update();
  emit requiredWidthChanged();
}

void TimelineLegend::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  refresh();
}

void TimelineLegend::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QFont heading = headingFont(font());
  for (const Item& item : m_items) {
    if (item.entry < 0) {
      painter.setFont(heading);
      painter.setPen(palette().color(QPalette::PlaceholderText));
      painter.drawText(item.rect, Qt::AlignLeft | Qt::AlignVCenter, item.text);
      continue;
    }
    const TimelinePlot::LegendEntry& entry = m_entries[item.entry];
    const double alpha = entry.shown ? 1.0 : kHiddenAlpha;
    QPen pen = entry.pen;
    QColor penColor = pen.color();
    penColor.setAlphaF(static_cast<float>(alpha * penColor.alphaF()));
    pen.setColor(penColor);
    painter.setPen(pen);
    const qreal y = item.rect.center().y() + 0.5;
    painter.drawLine(QPointF(item.rect.left() + 1, y), QPointF(item.rect.left() + kSample - 1, y));
    QColor text = palette().color(QPalette::Text);
    text.setAlphaF(static_cast<float>(alpha));
    painter.setFont(font());
    painter.setPen(text);
    painter.drawText(item.rect.adjusted(kSample + kSampleGap, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, item.text);
  }
}

void TimelineLegend::mousePressEvent(QMouseEvent* event) {
  for (const Item& item : m_items) {
    if (item.entry >= 0 && event->button() == Qt::LeftButton && item.rect.contains(event->position().toPoint())) {
      m_plot->toggleLegendEntry(item.entry);
      event->accept();
      return;
    }
  }
  QWidget::mousePressEvent(event);
}

bool TimelineLegend::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    for (const Item& item : m_items) {
      if (item.entry >= 0 && item.rect.contains(help->pos())) {
        const TimelinePlot::LegendEntry& entry = m_entries[item.entry];
        QToolTip::showText(help->globalPos(),
                           entry.toolTip + (entry.shown ? tr(" (click to hide)") : tr(" (hidden; click to show)")),
                           this, item.rect);
        return true;
      }
    }
    QToolTip::hideText();
    event->ignore();
    return true;
  }
  return QWidget::event(event);
}

}  // namespace intentscope::widgets
