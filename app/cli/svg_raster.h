#pragma once

// Rasterizes the report's SVG figures to PNG with QtSvg (the engine writes
// SVG only; Qt stays out of the engine). Available when the GUI libraries
// are built (INTENTSCOPE_CLI_PNG); otherwise only SVGs are written.

#include <filesystem>
#include <string>

namespace intentscope::cli {

/// Whether this build can write PNG figures.
bool CanRasterize();

/// Renders `svg` to `png` at `scale` × its size. Throws std::runtime_error
/// naming the file on failure.
void SvgToPng(const std::string& svg, const std::filesystem::path& png, double scale = 2.0);

}  // namespace intentscope::cli
