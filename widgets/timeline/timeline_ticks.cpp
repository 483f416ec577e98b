#include "widgets/timeline/timeline_ticks.h"

#include <algorithm>
#include <cmath>

namespace intentscope::widgets {

double niceCeil(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= x * (1.0 - 1e-12)) return m * decade;
  return 10.0 * decade;
}

double niceStep(double span, int maxIntervals) { return niceCeil(std::abs(span) / std::max(1, maxIntervals)); }

QList<double> tickValues(double low, double high, double step, double anchor) {
  QList<double> values;
  if (!(step > 0.0) || !(high >= low)) return values;
  const double tolerance = 1e-9;
  const double first = std::ceil((low - anchor) / step - tolerance);
  const double last = std::floor((high - anchor) / step + tolerance);
  for (double k = first; k <= last && values.size() < 1000; k += 1.0)
    values.append(k == 0.0 ? anchor : anchor + k * step);
  return values;
}

QString tickLabel(double value, double step, const QLocale& locale) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  const double rounded = std::round(value * std::pow(10.0, decimals)) / std::pow(10.0, decimals);
  return locale.toString(rounded == 0.0 ? 0.0 : rounded, 'f', decimals);
}

}  // namespace intentscope::widgets
