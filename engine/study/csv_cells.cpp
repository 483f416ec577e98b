#include "engine/study/csv_cells.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <limits>
#include <system_error>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::study {
namespace {

std::string_view Chomp(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

void Split(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const void* comma = std::memchr(line.data() + start, ',', line.size() - start);
    if (comma == nullptr) {
      cells.push_back(line.substr(start));
      return;
    }
    const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(comma) - line.data());
    cells.push_back(line.substr(start, at - start));
    start = at + 1;
  }
}

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// Whether only blank lines remain from `p` on (the rows have ended).
bool OnlyBlankLines(const char* p, const char* end) { return std::all_of(p, end, IsBlank); }

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return (x | 0x20) == (y | 0x20); });
}

// 0/1 flag; returns -1 if the cell is not one.
int ParseBoolCell(std::string_view cell) {
  if (cell == "0") return 0;
  if (cell == "1") return 1;
  if (EqualsIgnoringCase(cell, "false")) return 0;
  if (EqualsIgnoringCase(cell, "true")) return 1;
  double v = 0.0;
  if (ParseNumberCell(cell, v) == CellParse::kOk && (v == 0.0 || v == 1.0)) return v == 1.0;
  return -1;
}

void SplitRow(const std::string& file, std::size_t line_number, std::string_view line, std::size_t columns,
              std::vector<std::string_view>& cells) {
  Split(line, cells);
  if (cells.size() < columns) {
    throw InputError(file, line_number, cells.size() + 1, "",
                     fmt::format("truncated row: {} cells, the header has {}", cells.size(), columns));
  }
  if (cells.size() > columns) {
    throw InputError(file, line_number, columns + 1, "",
                     fmt::format("row has {} cells, the header has {}", cells.size(), columns));
  }
  if (std::memchr(line.data(), '"', line.size()) != nullptr) {
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (cells[c].find('"') != std::string_view::npos)
        throw InputError(file, line_number, c + 1, "", "quoted cells are not supported");
  }
}

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

// The fast path for the cells we write ("-12.345678"): at most 15 digits, no
// exponent. The mantissa and the power of ten are exact doubles, so the one
// division is correctly rounded: the same double std::from_chars gives.
// Returns the end of the number, or nullptr if the cell is not of this form.
const char* ParseSimpleDecimal(const char* p, const char* end, double& value) {
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  std::uint64_t mantissa = 0;
  int digits = 0, decimals = 0;
  for (; p < end && static_cast<unsigned>(*p - '0') < 10u; ++p, ++digits)
    mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
  if (digits == 0) return nullptr;
  if (p < end && *p == '.') {
    ++p;
    for (; p < end && static_cast<unsigned>(*p - '0') < 10u; ++p, ++digits, ++decimals)
      mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
    if (decimals == 0) return nullptr;
  }
  if (digits > 15) return nullptr;
  value = static_cast<double>(mantissa) / kPow10[decimals];
  if (negative) value = -value;
  return p;
}

// The plausible ranges (ColumnSpec::limit), in one pass over the parsed
// values; NaN, an allowed empty or missing cell, passes. The cell of a
// value beyond its range is found again in the text for the message: row r
// is line r + 2, since only blank lines after the last row are skipped.
void CheckLimits(const CsvTable& table, std::string_view text, std::size_t body) {
  const std::vector<ColumnSpec>& layout = *table.columns;
  const std::size_t n = layout.size();
  std::vector<double> limit(n);
  for (std::size_t k = 0; k < n; ++k) limit[k] = layout[k].kind == CellKind::kBool ? 1.0 : layout[k].limit;
  for (std::size_t r = 0; r < table.rows; ++r) {
    const double* row = &table.values[r * n];
    bool beyond = false;
    for (std::size_t k = 0; k < n; ++k) beyond |= std::abs(row[k]) > limit[k];
    if (!beyond) continue;
    std::size_t start = body;
    for (std::size_t skip = 0; skip < r; ++skip) start = text.find('\n', start) + 1;
    std::vector<std::string_view> cells;
    Split(Chomp(text.substr(start, text.find('\n', start) - start)), cells);
    for (std::size_t k = 0; k < n; ++k) {
      if (!(std::abs(row[k]) > limit[k])) continue;
      const std::size_t column = table.FileColumn(k);
      throw InputError(table.file, r + 2, column, layout[k].name,
                       fmt::format("{} is outside the plausible range -{:g} … {:g} of this column "
                                   "(docs/FORMAT.md, \"Limits\")",
                                   Excerpt(TrimCell(cells[column - 1])), limit[k], limit[k]));
    }
  }
}

}  // namespace

CsvHeader ReadCsvHeader(const std::string& file, std::string_view text) {
  CsvHeader header;
  std::size_t start = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") start = 3;
  const std::size_t eol = text.find('\n', start);
  const std::string_view line =
      Chomp(text.substr(start, eol == std::string_view::npos ? std::string_view::npos : eol - start));
  header.body = eol == std::string_view::npos ? text.size() : eol + 1;
  if (TrimCell(line).empty()) throw InputError(file, 1, 1, "", "empty file or header row (expected column names)");
  Split(line, header.names);
  for (std::size_t c = 0; c < header.names.size(); ++c) {
    header.names[c] = TrimCell(header.names[c]);
    if (header.names[c].empty()) throw InputError(file, 1, c + 1, "", "empty column name in the header");
  }
  return header;
}

CsvRows::CsvRows(std::string file, std::string_view text, std::size_t body, std::size_t columns)
    : file_(std::move(file)), text_(text), pos_(body), columns_(columns) {}

bool CsvRows::Next(std::vector<std::string_view>& cells) {
  if (pos_ >= text_.size() || OnlyBlankLines(text_.data() + pos_, text_.data() + text_.size())) return false;
  ++line_;
  const void* nl = std::memchr(text_.data() + pos_, '\n', text_.size() - pos_);
  const std::size_t eol =
      nl == nullptr ? text_.size() : static_cast<std::size_t>(static_cast<const char*>(nl) - text_.data());
  SplitRow(file_, line_, Chomp(text_.substr(pos_, eol - pos_)), columns_, cells);
  pos_ = eol + 1;
  return true;
}

std::string_view TrimCell(std::string_view cell) {
  while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t')) cell.remove_prefix(1);
  while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t')) cell.remove_suffix(1);
  return cell;
}

CellParse ParseNumberCell(std::string_view cell, double& value) {
  if (cell.empty()) return CellParse::kEmpty;
  const char* begin = cell.data();
  const char* end = begin + cell.size();
  if (*begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) return CellParse::kNotFinite;
  if (ec != std::errc() || ptr != end) return CellParse::kNotNumber;
  return std::isfinite(value) ? CellParse::kOk : CellParse::kNotFinite;
}

std::string DescribeCellProblem(CellParse problem, std::string_view cell) {
  switch (problem) {
    case CellParse::kOk:
      return "ok";
    case CellParse::kEmpty:
      return "empty cell (expected a number)";
    case CellParse::kNotNumber:
      return fmt::format("expected a number, got '{}' (non-numeric)", Excerpt(cell));
    case CellParse::kNotFinite:
      return fmt::format("NaN/Inf or out-of-range value '{}' is not allowed here", Excerpt(cell));
  }
  return "bad cell";
}

void ParseCsv(const std::string& file, std::string_view text, const std::vector<ColumnSpec>& layout,
              int validity_column, CsvTable& table) {
  const CsvHeader header = ReadCsvHeader(file, text);
  const std::size_t n_canon = layout.size();
  const std::size_t n_file = header.names.size();
  constexpr std::size_t kUnset = std::numeric_limits<std::size_t>::max();

  table.file = file;
  table.columns = &layout;
  table.file_columns.assign(n_canon, 0);
  std::vector<std::size_t> canon_of(n_file, kUnset);
  for (std::size_t c = 0; c < n_file; ++c) {
    const auto it =
        std::find_if(layout.begin(), layout.end(), [&](const ColumnSpec& s) { return s.name == header.names[c]; });
    if (it == layout.end()) {
      std::string expected;
      for (const ColumnSpec& s : layout) expected += (expected.empty() ? "" : ", ") + s.name;
      throw InputError(file, 1, c + 1, std::string(header.names[c]),
                       fmt::format("unknown column '{}' (expected {})", Excerpt(header.names[c]), expected));
    }
    const std::size_t k = static_cast<std::size_t>(it - layout.begin());
    if (table.file_columns[k] != 0)
      throw InputError(file, 1, c + 1, it->name, fmt::format("duplicate column '{}'", it->name));
    table.file_columns[k] = c + 1;
    canon_of[c] = k;
  }
  for (std::size_t k = 0; k < n_canon; ++k)
    if (table.file_columns[k] == 0)
      throw InputError(file, 1, 0, layout[k].name, fmt::format("missing column '{}'", layout[k].name));
  const std::size_t validity_file_column =
      validity_column < 0 ? kUnset : table.file_columns[static_cast<std::size_t>(validity_column)] - 1;

  // One row per line: reserve for all of them at once.
  const std::size_t lines =
      static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(header.body), text.end(), '\n')) +
      1;
  if (table.values.size() < lines * n_canon) table.values.resize(lines * n_canon);

  std::vector<std::string_view>& cells = table.cells;
  std::vector<CellKind> kind_of(n_file);
  for (std::size_t c = 0; c < n_file; ++c) kind_of[c] = layout[canon_of[c]].kind;
  std::size_t time_column = kUnset;
  for (std::size_t k = 0; k < n_canon; ++k)
    if (layout[k].kind == CellKind::kTime) time_column = k;
  table.rows = 0;
  double previous_time = 0.0;
  std::size_t line = 1;
  const char* const text_end = text.data() + text.size();
  for (const char* row = text.data() + header.body; row < text_end;) {
    ++line;
    const char* eol = static_cast<const char*>(std::memchr(row, '\n', static_cast<std::size_t>(text_end - row)));
    if (eol == nullptr) eol = text_end;
    const char* line_end = eol > row && eol[-1] == '\r' ? eol - 1 : eol;
    double* out = &table.values[table.rows * n_canon];

    // Fast path: every cell a plain decimal, flags 0/1, time increasing.
    bool fast = true;
    const char* p = row;
    for (std::size_t c = 0; c < n_file && fast; ++c) {
      double v = 0.0;
      const char* q = ParseSimpleDecimal(p, line_end, v);
      const bool last = c + 1 == n_file;
      if (q == nullptr || (last ? q != line_end : (q == line_end || *q != ','))) {
        fast = false;
        break;
      }
      switch (kind_of[c]) {
        case CellKind::kBool:
          fast = v == 0.0 || v == 1.0;
          break;
        case CellKind::kTime:
          fast = table.rows == 0 || v > previous_time;
          previous_time = v;
          break;
        default:
          break;
      }
      out[canon_of[c]] = v;
      p = q + 1;
    }
    if (!fast) {
      if (OnlyBlankLines(row, text_end)) break;  // blank lines after the last row
      // The general path: trimming, words for flags, empty and NaN cells,
      // and every error with its line and column.
      SplitRow(file, line, std::string_view(row, static_cast<std::size_t>(line_end - row)), n_file, cells);
      if (table.rows > 0 && time_column != kUnset)
        previous_time = table.values[(table.rows - 1) * n_canon + time_column];
      bool row_valid = true;
      if (validity_file_column != kUnset) {
        const std::string_view cell = TrimCell(cells[validity_file_column]);
        const int flag = ParseBoolCell(cell);
        if (flag < 0)
          throw InputError(file, line, validity_file_column + 1, layout[static_cast<std::size_t>(validity_column)].name,
                           fmt::format("expected 0 or 1, got '{}'", Excerpt(cell)));
        row_valid = flag == 1;
      }
      for (std::size_t c = 0; c < n_file; ++c) {
        const std::size_t k = canon_of[c];
        const ColumnSpec& spec = layout[k];
        const std::string_view cell = TrimCell(cells[c]);
        if (spec.kind == CellKind::kBool) {
          const int flag = ParseBoolCell(cell);
          if (flag < 0)
            throw InputError(file, line, c + 1, spec.name, fmt::format("expected 0 or 1, got '{}'", Excerpt(cell)));
          out[k] = flag;
          continue;
        }
        double v = 0.0;
        const CellParse parsed = ParseNumberCell(cell, v);
        if (parsed != CellParse::kOk) {
          const bool may_be_missing = spec.kind == CellKind::kGazeDirection && !row_valid &&
                                      (parsed == CellParse::kEmpty || parsed == CellParse::kNotFinite);
          if (!may_be_missing) {
            std::string problem = DescribeCellProblem(parsed, cell);
            if (spec.kind == CellKind::kGazeDirection && parsed != CellParse::kNotNumber)
              problem += " (gaze direction may be empty or NaN only where valid is 0)";
            throw InputError(file, line, c + 1, spec.name, problem);
          }
          v = std::numeric_limits<double>::quiet_NaN();
        }
        if (spec.kind == CellKind::kTime) {
          if (table.rows > 0 && v == previous_time)
            throw InputError(file, line, c + 1, spec.name,
                             fmt::format("duplicate time {} (time must increase strictly)", Excerpt(cell)));
          if (table.rows > 0 && v < previous_time)
            throw InputError(file, line, c + 1, spec.name,
                             fmt::format("time {} is before the previous row's {} (non-monotonic; "
                                         "time must increase strictly)",
                                         Excerpt(cell), previous_time));
          previous_time = v;
        }
        out[k] = v;
      }
    }
    ++table.rows;
    row = eol + 1;
  }
  if (table.rows == 0) throw InputError(file, 2, 0, "", "no samples (expected at least one row after the header)");
  CheckLimits(table, text, header.body);
}

void AppendDecimal(std::string& out, double value) {
  constexpr double kScale = 1e6;
  if (!(std::abs(value) < 9e12)) {  // beyond what the integer path holds (and non-finite)
    fmt::format_to(std::back_inserter(out), "{:.6f}", value);
    return;
  }
  long long n = std::llround(value * kScale);
  if (n < 0) {
    out.push_back('-');
    n = -n;
  }
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, n / 1'000'000);
  out.append(buf, r.ptr);
  long long frac = n % 1'000'000;
  if (frac == 0) return;
  char digits[6];
  for (int k = 5; k >= 0; --k, frac /= 10) digits[k] = static_cast<char>('0' + frac % 10);
  int len = 6;
  while (digits[len - 1] == '0') --len;
  out.push_back('.');
  out.append(digits, static_cast<std::size_t>(len));
}

}  // namespace intentscope::study
