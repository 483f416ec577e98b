// intentscope-cli spline: Hobby spline control points (MetaPost semantics,
// engine/motion/hobby_spline.h) for JSON lines on stdin.
//
// Each non-blank input line is {"p0":[..],"d0":[..],"p1":[..],"d1":[..],"tension":1}
// with 2 or 3 coordinates per vector; "d1" may be omitted (a free end, curl 1)
// and "tension" (default 1, at least 0.75) applies at both ends. Each
// non-blank line gets one output line, {"c0":[..],"c1":[..]} (the two inner
// control points), or `null` when the line is bad — so output line k always
// answers input line k — and the error, naming the line, goes to stderr. The
// exit code is non-zero when any line failed.

#include <cstddef>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "engine/common/input_error.h"
#include "engine/common/json_file.h"
#include "engine/motion/hobby_spline.h"

namespace intentscope::cli {
namespace {

constexpr const char* kStdin = "<stdin>";

std::vector<double> ReadVector(const nlohmann::json& line, const char* field, std::size_t number, bool required) {
  if (!line.contains(field)) {
    if (required) throw InputError(kStdin, number, 0, field, "missing; expected an array of 2 or 3 numbers");
    return {};
  }
  const nlohmann::json& v = line.at(field);
  if (!v.is_array() || (v.size() != 2 && v.size() != 3)) {
    throw InputError(kStdin, number, 0, field,
                     fmt::format("expected an array of 2 or 3 numbers, got {}", QuoteJson(v)));
  }
  std::vector<double> out;
  for (const nlohmann::json& x : v) {
    if (!x.is_number())
      throw InputError(kStdin, number, 0, field, fmt::format("expected numbers, got {}", QuoteJson(v)));
    out.push_back(x.get<double>());
  }
  return out;
}

template <int D>
Eigen::Matrix<double, D, 1> ToEigen(const std::vector<double>& v) {
  Eigen::Matrix<double, D, 1> out;
  for (int i = 0; i < D; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

template <int D>
nlohmann::json Controls(const std::vector<double>& p0, const std::vector<double>& d0, const std::vector<double>& p1,
                        const std::vector<double>& d1, const motion::HobbyTension& tension) {
  const motion::CubicBezier<D> b =
      d1.empty() ? motion::HobbySegmentFreeEnd(ToEigen<D>(p0), ToEigen<D>(d0), ToEigen<D>(p1), 1.0, tension)
                 : motion::HobbySegment(ToEigen<D>(p0), ToEigen<D>(d0), ToEigen<D>(p1), ToEigen<D>(d1), tension);
  nlohmann::json out;
  out["c0"] = std::vector<double>(b.c0.data(), b.c0.data() + D);
  out["c1"] = std::vector<double>(b.c1.data(), b.c1.data() + D);
  return out;
}

nlohmann::json SolveLine(const std::string& text, std::size_t number) {
  nlohmann::json line;
  try {
    line = ParseJson(text, kStdin);
  } catch (const InputError& e) {  // its line is the text's, which is line `number` of stdin
    throw InputError(kStdin, number, e.column(), e.field(), e.problem());
  }
  if (!line.is_object()) throw InputError(kStdin, number, 0, "", "expected a JSON object");
  const std::vector<double> p0 = ReadVector(line, "p0", number, true);
  const std::vector<double> d0 = ReadVector(line, "d0", number, true);
  const std::vector<double> p1 = ReadVector(line, "p1", number, true);
  const std::vector<double> d1 = ReadVector(line, "d1", number, false);
  const std::size_t dim = p0.size();
  if (d0.size() != dim || p1.size() != dim || (!d1.empty() && d1.size() != dim)) {
    throw InputError(kStdin, number, 0, "", "p0, d0, p1 and d1 must all have the same number of coordinates");
  }
  motion::HobbyTension tension;
  if (line.contains("tension")) {
    if (!line.at("tension").is_number()) {
      throw InputError(kStdin, number, 0, "tension",
                       fmt::format("expected a number, got {}", QuoteJson(line.at("tension"))));
    }
    tension.start = tension.end = line.at("tension").get<double>();
  }
  try {
    return dim == 2 ? Controls<2>(p0, d0, p1, d1, tension) : Controls<3>(p0, d0, p1, d1, tension);
  } catch (const InputError& e) {
    throw InputError(kStdin, number, 0, e.field(), e.problem());
  }
}

}  // namespace

void AddSplineCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "spline",
      "Hobby spline control points (MetaPost semantics) for JSON lines on stdin: "
      "{\"p0\":[..],\"d0\":[..],\"p1\":[..],\"d1\":[..],\"tension\":1} -> {\"c0\":[..],\"c1\":[..]}");
  cmd->callback([] {
    std::string text;
    std::size_t number = 0, lines = 0, failed = 0;
    while (std::getline(std::cin, text)) {
      ++number;
      if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
      ++lines;
      try {
        std::cout << SolveLine(text, number).dump() << '\n';
      } catch (const InputError& e) {
        ++failed;
        std::cout << "null\n";
        std::cerr << "intentscope-cli spline: " << e.what() << '\n';
      }
    }
    std::cout.flush();
    if (failed > 0) throw std::runtime_error(fmt::format("spline: {} of {} lines failed", failed, lines));
  });
}

}  // namespace intentscope::cli
