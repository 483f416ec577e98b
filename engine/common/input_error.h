#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace intentscope {

/// Bad input from outside the program: a file that does not parse, a field
/// that is missing or out of range. The message always names where the
/// problem is (file, and line/column or field when known) and what was
/// expected, so a researcher can fix the file without reading our code.
///
/// Loaders throw this and nothing else for bad input; they never return a
/// half-loaded object.
class InputError : public std::runtime_error {
 public:
  /// `line` and `column` are 1-based; 0 means "not applicable".
  InputError(std::string file, std::size_t line, std::size_t column, std::string field,
             std::string problem);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t column() const { return column_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string field_;
  std::string problem_;
};

}  // namespace intentscope
