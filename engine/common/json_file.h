#pragma once

// Reading JSON from outside the program (manifests, scenes, models, HMM and
// label-version files), the one way every reader does it:
//  - nesting is limited to kMaxJsonDepth levels while parsing, so a hostile
//    file cannot exhaust the stack of whatever walks or prints the value;
//  - syntax errors, numbers beyond the range of a double (`1e400`) and too
//    deep nesting are InputErrors with the file, line and column and, where
//    known, the JSON path of the value (`participants[0].frame_rate`);
//  - values quoted in error messages are shortened (QuoteJson), and
//    integers are read without wrapping (JsonInteger).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace intentscope {

/// Deepest nesting of arrays and objects accepted (the files we read need 6).
inline constexpr int kMaxJsonDepth = 64;

struct TextPosition {
  std::size_t line = 0;    ///< 1-based
  std::size_t column = 0;  ///< 1-based, in bytes
};

/// Line and column of byte `offset` of `text` (clamped to its end).
TextPosition PositionOfOffset(std::string_view text, std::size_t offset);

/// Parses `text` (RFC 8259, as nlohmann::json does) with at most
/// kMaxJsonDepth levels of nesting. Throws InputError(file, line, column,
/// path, "invalid JSON: …") for a syntax error, a number out of the range of
/// a double, or deeper nesting; the message quotes at most kMaxQuotedChars
/// characters of the offending token.
nlohmann::json ParseJson(std::string_view text, const std::string& file);

/// ReadRegularFile (at most kMaxJsonFileBytes) and ParseJson.
nlohmann::json ReadJsonFile(const std::filesystem::path& file);

/// A JSON value as an error message quotes it: its compact text, shortened
/// to kMaxQuotedChars characters with "…" (large values are never printed
/// whole, not even internally).
std::string QuoteJson(const nlohmann::json& value);

/// The value if it is an integer that fits std::int64_t exactly; nullopt for
/// anything else (a float such as 1.0 or 1e3, a string, an integer beyond
/// the range such as 18446744073709551615). Never wraps: 4294967297 is
/// 4294967297, not 1.
std::optional<std::int64_t> JsonInteger(const nlohmann::json& value);

}  // namespace intentscope
