#include "engine/importers/source_table.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/common/input_error.h"
#include "engine/study/csv_cells.h"
#include "engine/common/read_file.h"

namespace intentscope::importers {
namespace {

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return (x | 0x20) == (y | 0x20); });
}

}  // namespace

SourceTable::SourceTable(std::string file) : file_(std::move(file)) {
  ReadRegularFile(file_, text_, kMaxTableFileBytes);
  bytes_ = text_.size();
  const study::CsvHeader header = study::ReadCsvHeader(file_, text_);
  header_.assign(header.names.begin(), header.names.end());
  body_ = header.body;
}

std::size_t SourceTable::Require(std::string_view name, std::string_view asked_by) {
  for (std::size_t s = 0; s < slots_.size(); ++s)
    if (slots_[s].name == name) return s;
  std::size_t found = 0;
  for (std::size_t c = 0; c < header_.size(); ++c) {
    if (header_[c] != name) continue;
    if (found != 0)
      throw InputError(file_, 1, c + 1, std::string(name),
                       fmt::format("duplicate column '{}' (asked for by {})", name, asked_by));
    found = c + 1;
  }
  if (found == 0) {
    throw InputError(
        file_, 1, 0, std::string(name),
        fmt::format("missing column '{}' ({} names it; the header has {})", name, asked_by, fmt::join(header_, ", ")));
  }
  slots_.push_back({std::string(name), found});
  return slots_.size() - 1;
}

void SourceTable::Parse() {
  const std::size_t n_slots = slots_.size();
  // Which slot each file column feeds (or none), so that each row's cells
  // are looked at once.
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> slot_of(header_.size(), kNone);
  for (std::size_t s = 0; s < n_slots; ++s) slot_of[slots_[s].file_column - 1] = s;

  const std::string_view text(text_);
  const std::size_t expected_rows =
      static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(body_), text.end(), '\n')) + 1;
  values_.clear();
  values_.reserve(expected_rows * n_slots);
  lines_.clear();
  lines_.reserve(expected_rows);

  study::CsvRows rows(file_, text, body_, header_.size());
  std::vector<std::string_view> cells;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  while (rows.Next(cells)) {
    lines_.push_back(rows.line());
    const std::size_t base = values_.size();
    values_.resize(base + n_slots, nan);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::size_t s = slot_of[c];
      if (s == kNone) continue;
      const std::string_view cell = study::TrimCell(cells[c]);
      double v = 0.0;
      switch (study::ParseNumberCell(cell, v)) {
        case study::CellParse::kOk:
          values_[base + s] = v;
          break;
        case study::CellParse::kEmpty:
        case study::CellParse::kNotFinite:
          break;  // a missing value
        case study::CellParse::kNotNumber:
          if (EqualsIgnoringCase(cell, "true")) {
            values_[base + s] = 1.0;
          } else if (EqualsIgnoringCase(cell, "false")) {
            values_[base + s] = 0.0;
          } else {
            throw InputError(file_, rows.line(), c + 1, slots_[s].name,
                             fmt::format("expected a number, got '{}'", Excerpt(cell)));
          }
          break;
      }
    }
  }
  // The text is not needed any more; keep the memory low for big logs.
  std::string().swap(text_);
}

}  // namespace intentscope::importers
