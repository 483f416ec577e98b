#include "engine/common/input_error.h"

#include <fmt/format.h>

namespace intentscope {
namespace {

std::string Describe(const std::string& file, std::size_t line, std::size_t column,
                     const std::string& field, const std::string& problem) {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line > 0) where += fmt::format(":{}", line);
  if (column > 0) where += fmt::format(":{}", column);
  if (!field.empty()) where += fmt::format(" ({})", field);
  return fmt::format("{}: {}", where, problem);
}

}  // namespace

InputError::InputError(std::string file, std::size_t line, std::size_t column,
                       std::string field, std::string problem)
    : std::runtime_error(Describe(file, line, column, field, problem)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

}  // namespace intentscope
