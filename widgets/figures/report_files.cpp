#include "widgets/figures/report_files.h"

#include "engine/eval/report.h"
#include "widgets/figures/svg_raster.h"

namespace intentscope::figures {

std::vector<std::filesystem::path> WriteReportFiles(const eval::Report& report, const std::filesystem::path& dir,
                                                    bool rasters) {
  std::vector<std::filesystem::path> written = eval::WriteReport(report, dir);
  if (!rasters) return written;
  for (const eval::Figure& f : eval::ReportFigures(report)) {
    const auto png = dir / (f.name + ".png");
    SvgToPng(f.svg, png);
    written.push_back(png);
    const auto pdf = dir / (f.name + ".pdf");
    SvgToPdf(f.svg, pdf);
    written.push_back(pdf);
  }
  return written;
}

}  // namespace intentscope::figures
