#pragma once

// The CSV dialect of the study's stream and label files (docs/FORMAT.md):
// comma-separated, one header row, one row per sample, LF or CRLF line ends,
// no quoting (cells are numbers, 0/1 flags or plain ids); spaces around a
// cell are ignored; a UTF-8 byte-order mark before the header is skipped.
// Internal to engine/study (the loaders and savers); kept apart so that the cell rules
// can be tested on their own.
//
// Positions in errors: line 1 is the header; column is the 1-based CSV cell
// number (not a character offset); 0 means "not applicable" (e.g. a column
// missing from the header).

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace intentscope::study {

/// What a column may hold.
enum class CellKind {
  kNumber,         ///< finite number
  kTime,           ///< finite number, strictly increasing down the column
  kBool,           ///< 0/1 (also true/false, any case, or 0.0/1.0)
  kGazeDirection,  ///< finite number; empty/NaN allowed only where the row's validity flag is 0
};

struct ColumnSpec {
  std::string name;
  CellKind kind = CellKind::kNumber;
  /// Largest |value| accepted: the plausible range (not for kBool).
  double limit = std::numeric_limits<double>::infinity();
};

struct CsvHeader {
  std::vector<std::string_view> names;  ///< trimmed cells of line 1 (views into the text)
  std::size_t body = 0;                 ///< offset of line 2 in the text
};

/// Splits line 1. Throws InputError(file, 1, …) if the text is empty or a
/// header cell is empty.
CsvHeader ReadCsvHeader(const std::string& file, std::string_view text);

/// Walks the rows after the header. Next() fills `cells` (untrimmed views)
/// and returns false at the end of the text; a final line end is optional,
/// and blank lines (empty, or only spaces, tabs and CR) after the last row
/// are ignored.
/// Throws InputError at (line, cell) for a row with fewer cells than the
/// header ("truncated row") or more, and for a quote character.
class CsvRows {
 public:
  CsvRows(std::string file, std::string_view text, std::size_t body, std::size_t columns);
  bool Next(std::vector<std::string_view>& cells);
  std::size_t line() const { return line_; }  ///< of the row last returned

 private:
  std::string file_;
  std::string_view text_;
  std::size_t pos_;
  std::size_t columns_;
  std::size_t line_ = 1;
};

std::string_view TrimCell(std::string_view cell);

enum class CellParse { kOk, kEmpty, kNotNumber, kNotFinite };
/// Parses a trimmed cell as a double with std::from_chars (a leading '+' is
/// allowed); kNotFinite for nan/inf and values out of double range.
CellParse ParseNumberCell(std::string_view cell, double& value);
/// "empty cell (expected a number)", "expected a number, got 'x'", ….
std::string DescribeCellProblem(CellParse problem, std::string_view cell);

/// A parsed stream: `values` is row-major, rows × columns->size(), in the
/// canonical order of the layout (not the file's). Empty or NaN cells that
/// the layout allows are stored as NaN.
struct CsvTable {
  std::string file;
  const std::vector<ColumnSpec>* columns = nullptr;
  std::vector<std::size_t> file_columns;  ///< canonical index → 1-based file column
  std::size_t rows = 0;
  std::vector<double> values;
  std::vector<std::string_view> cells;  ///< scratch for one row's cells

  std::size_t FileColumn(std::size_t canonical) const { return file_columns[canonical]; }
  const std::string& Name(std::size_t canonical) const { return (*columns)[canonical].name; }
};

/// Parses a whole stream file whose header must hold exactly the columns of
/// `layout` (any order); blank lines after the last row are ignored. `validity_column` is the canonical index of the
/// kBool column that licenses empty kGazeDirection cells, or -1. The layout
/// must outlive the table's use. Throws InputError (file, line, column,
/// field) for unknown, duplicate or missing columns, truncated or long
/// rows, bad cells, values outside a column's `limit`, non-increasing time,
/// and a file without rows. Cells are quoted with Excerpt.
void ParseCsv(const std::string& file, std::string_view text, const std::vector<ColumnSpec>& layout,
              int validity_column, CsvTable& table);

/// Appends `value` (finite) with 6 decimals, trailing zeros and a trailing
/// point dropped ("0.25", "-1", "0.000001"); values rounding to zero print "0".
void AppendDecimal(std::string& out, double value);

}  // namespace intentscope::study
