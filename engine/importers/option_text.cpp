#include "engine/importers/option_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <type_traits>

#include <fmt/format.h>

namespace intentscope::importers {
namespace {

// What std::stod / std::stoll accept around the digits (C-locale white
// space, one sign; stod also hexadecimal "0x…"), so that the CLI reads the
// values it always read; the digits themselves go to std::from_chars, which
// ignores the locale.
template <typename T>
bool ParseWhole(std::string_view cell, T& value) {
  const char* p = cell.data();
  const char* const end = cell.data() + cell.size();
  while (p != end && (*p == ' ' || (*p >= '\t' && *p <= '\r'))) ++p;
  const char* const sign = p;
  if (p != end && (*p == '+' || *p == '-')) ++p;
  if (p == end || *p == '+' || *p == '-') return false;
  const bool negative = *sign == '-';
  if constexpr (std::is_floating_point_v<T>) {
    if (end - p >= 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
      p += 2;
      if (p == end || *p == '+' || *p == '-') return false;
      const auto [ptr, ec] = std::from_chars(p, end, value, std::chars_format::hex);
      if (negative) value = -value;
      return ec == std::errc() && ptr == end;
    }
  }
  // from_chars takes a '-' but not a '+'.
  const auto [ptr, ec] = std::from_chars(negative ? sign : p, end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

std::vector<double> ParseNumberList(std::string_view text, std::size_t n, std::string_view field) {
  std::vector<double> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string_view cell = text.substr(pos, comma - pos);
    double v = 0.0;
    if (!ParseWhole(cell, v) || !std::isfinite(v))
      throw std::invalid_argument(fmt::format("{}: '{}' is not a number (in '{}')", field, cell, text));
    out.push_back(v);
    pos = comma + 1;
  }
  if (out.size() != n)
    throw std::invalid_argument(fmt::format("{}: expected {} comma-separated numbers, got '{}'", field, n, text));
  return out;
}

Eigen::Vector3d ParseBoxSize(std::string_view text, std::string_view field) {
  const std::vector<double> v = ParseNumberList(text, 3, field);
  return {v[0], v[1], v[2]};
}

std::pair<std::string, std::string> ParseNamedValue(std::string_view text, std::string_view field) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw std::invalid_argument(fmt::format("{}: expected NAME=…, got '{}'", field, text));
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

std::pair<std::string, Eigen::Vector3d> ParseObjectBox(std::string_view text, std::string_view field) {
  auto [name, size] = ParseNamedValue(text, field);
  return {std::move(name), ParseBoxSize(size, field)};
}

PlaceRegion ParsePlaceRegion(std::string_view text, std::string_view field) {
  auto [name, rest] = ParseNamedValue(text, field);
  const std::vector<double> v = ParseNumberList(rest, 6, field);
  return {std::move(name),
          {Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Quaterniond::Identity()},
          Eigen::Vector3d(v[3], v[4], v[5])};
}

std::optional<std::int64_t> ParseClockOffset(std::string_view text, std::string_view field) {
  if (text == "derived") return std::nullopt;
  long long v = 0;
  if (!ParseWhole(text, v))
    throw std::invalid_argument(fmt::format("{}: expected an integer or 'derived', got '{}'", field, text));
  return static_cast<std::int64_t>(v);
}

}  // namespace intentscope::importers
