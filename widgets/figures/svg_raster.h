#pragma once

// Rasterizes the report's SVG figures to PNG and PDF with QtSvg (the engine
// writes SVG only; Qt stays out of the engine): one implementation for
// `intentscope-cli evaluate` and the desktop tool's figure export. Its own
// library (Qt Gui and Svg, no widgets), so the CLI links it without QtWidgets.

#include <filesystem>
#include <string>

namespace intentscope::figures {

/// Resolution of the report's PNG figures: what journals ask of line art
/// with grey levels (IEEE: 300 dpi and more).
inline constexpr double kFigureDpi = 300;

/// Renders `svg` to `png` at `dpi`, the image's physical size that of the
/// figure: the engine's figures measure their viewBox in pt
/// (engine/eval/svg_figure.h), so a 3.5 in figure becomes 1050 px wide at
/// 300 dpi, and the PNG records its dpi so that it is placed at 3.5 in.
/// Throws std::runtime_error naming the file on failure.
void SvgToPng(const std::string& svg, const std::filesystem::path& png, double dpi = kFigureDpi);

/// Renders `svg` to a one-page PDF of the figure's physical size (its
/// viewBox in pt), as vector graphics with the text kept as text, for
/// pdflatex. Written beside and renamed, so a figure is never torn. Throws
/// std::runtime_error naming the file on failure.
void SvgToPdf(const std::string& svg, const std::filesystem::path& pdf);

}  // namespace intentscope::figures
