#include "engine/common/input_error.h"

#include <fmt/format.h>

namespace intentscope {
namespace {

constexpr std::size_t kMaxProblemChars = 1000;

std::string Describe(const std::string& file, std::size_t line, std::size_t column, const std::string& field,
                     const std::string& problem) {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line > 0) where += fmt::format(":{}", line);
  if (column > 0) where += fmt::format(":{}", column);
  if (!field.empty()) where += fmt::format(" ({})", field);
  return fmt::format("{}: {}", where, problem);
}

}  // namespace

std::string Excerpt(std::string_view text, std::size_t max_chars) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;  // inside a UTF-8 sequence
    if (chars++ == max_chars) return std::string(text.substr(0, i)) + "…";
  }
  return std::string(text);
}

InputError::InputError(std::string file, std::size_t line, std::size_t column, std::string field, std::string problem)
    : std::runtime_error(Describe(file, line, column, Excerpt(field), Excerpt(problem, kMaxProblemChars))),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(Excerpt(field)),
      problem_(Excerpt(problem, kMaxProblemChars)) {}

}  // namespace intentscope
