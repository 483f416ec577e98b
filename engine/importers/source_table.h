#pragma once

// A CSV file of a recording made elsewhere, read column by column (internal
// to engine/importers). The dialect is the study's (engine/study/csv_cells.h:
// comma-separated, one header row, no quoting, spaces around cells ignored,
// LF or CRLF, UTF-8 BOM skipped); only the columns asked for are parsed.
//
// Cells: numbers (std::from_chars), "true"/"false" (any case) as 1/0;
// empty, NaN and ±Inf cells are kept as NaN (a missing value — what the
// stream makes of it is the importer's business). Anything else throws
// InputError at its line and cell.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace intentscope::importers {

class SourceTable {
 public:
  /// Reads `file`'s header. Throws InputError if it cannot be read or has no header.
  explicit SourceTable(std::string file);

  const std::string& file() const { return file_; }
  /// The slot of column `name` (asking twice gives the same slot). Throws
  /// InputError(file, 1, 0, name, "missing column … (<asked_by> names it; …)")
  /// when the header has no such column: `asked_by` says who wants it ("the
  /// mapping's streams.gaze.time", "the HOT3D pose file format").
  std::size_t Require(std::string_view name, std::string_view asked_by);
  /// Parses every row's requested cells. Call once, after the Require calls.
  void Parse();

  std::size_t rows() const { return lines_.size(); }
  /// Value of `slot` in `row` (NaN for a missing value).
  double At(std::size_t row, std::size_t slot) const { return values_[row * slots_.size() + slot]; }
  std::size_t Line(std::size_t row) const { return lines_[row]; }                  ///< 1-based
  std::size_t Column(std::size_t slot) const { return slots_[slot].file_column; }  ///< 1-based cell number
  const std::string& Name(std::size_t slot) const { return slots_[slot].name; }
  std::size_t bytes() const { return bytes_; }  ///< size of the file

 private:
  struct Slot {
    std::string name;
    std::size_t file_column = 0;
  };
  std::string file_;
  std::string text_;
  std::vector<std::string> header_;
  std::size_t body_ = 0;
  std::size_t bytes_ = 0;
  std::vector<Slot> slots_;
  std::vector<double> values_;  // row-major, rows × slots
  std::vector<std::size_t> lines_;
};

}  // namespace intentscope::importers
