#pragma once

#include <string>
#include <string_view>

namespace intentscope {

/// One CSV cell as RFC 4180 writes it: as is, or in double quotes (inner
/// quotes doubled) when it holds a comma, a quote or a line break.
inline std::string CsvCell(std::string_view cell) {
  if (cell.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(cell);
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace intentscope
