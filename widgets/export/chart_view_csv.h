#pragma once

#include <string>

class QWidget;

namespace intentscope::widgets {

/// The data of every Qt Charts view below `root` (the timelines) as one CSV
/// in long form — plot,series,x,y — in the order the plots are laid out and
/// their series drawn; each plot named by its chart's title or, without
/// one, its object name.
std::string ChartViewsCsv(const QWidget* root);

}  // namespace intentscope::widgets
