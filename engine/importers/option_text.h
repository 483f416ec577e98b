#pragma once

// The text forms of the HOT3D importer's options (docs/IMPORT.md, "Options"),
// parsed once for every front end: `intentscope-cli import hot3d` reads them
// from its flags, File → Import Recording… from its fields. Each function
// names the option or field it parses in its message (`field`: "--object-box"
// in the CLI, "Object boxes, line 2" in the dialog), so the researcher sees
// which value to fix.
//
// Numbers are read with std::from_chars, independent of the C locale (the
// desktop tool runs under the user's LC_NUMERIC, where std::stod would stop
// at the '.' of "0.16" in a German locale): a decimal or exponent form with
// optional leading white space and one optional sign.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "engine/importers/grasp_derivation.h"

namespace intentscope::importers {

/// "a,b,c": exactly `n` finite numbers, comma-separated. Throws
/// std::invalid_argument "<field>: 'x' is not a number (in '<text>')" for a
/// cell that is not one (empty, trailing characters, nan, inf, out of range),
/// and "<field>: expected <n> comma-separated numbers, got '<text>'".
std::vector<double> ParseNumberList(std::string_view text, std::size_t n, std::string_view field);

/// "SX,SY,SZ" (m): a box's full edge lengths (--hand-box, --default-object-box).
/// Throws as ParseNumberList; that they are > 0 is Hot3dOptions' check (CheckHot3dOptions).
Eigen::Vector3d ParseBoxSize(std::string_view text, std::string_view field);

/// "NAME=rest": the name (not empty) and what follows the first '='. Throws
/// std::invalid_argument "<field>: expected NAME=…, got '<text>'".
std::pair<std::string, std::string> ParseNamedValue(std::string_view text, std::string_view field);

/// "NAME=SX,SY,SZ" (--object-box): an object's instance name and its box
/// (m, in its frame, centred at its origin), for Hot3dOptions::object_boxes.
std::pair<std::string, Eigen::Vector3d> ParseObjectBox(std::string_view text, std::string_view field);

/// "NAME=CX,CY,CZ,SX,SY,SZ" (--place-region): an axis-aligned box in HOT3D's
/// world (m), centre then full edge lengths, for Hot3dOptions::place_regions.
PlaceRegion ParsePlaceRegion(std::string_view text, std::string_view field);

/// "derived" (nullopt: Hot3dOptions derives it) or an integer number of ns
/// (device_time_ns − timecode_ns, --clock-offset-ns). Throws
/// std::invalid_argument "<field>: expected an integer or 'derived', got '<text>'".
std::optional<std::int64_t> ParseClockOffset(std::string_view text, std::string_view field);

}  // namespace intentscope::importers
