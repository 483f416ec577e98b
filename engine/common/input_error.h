#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace intentscope {

/// How much of a value read from a file an error message quotes.
inline constexpr std::size_t kMaxQuotedChars = 80;

/// `text` as an error message quotes it: unchanged if at most `max_chars`
/// characters (UTF-8 code points), else its first `max_chars` followed by
/// "…" — so a 10 MB cell or JSON string never ends up whole in a message.
std::string Excerpt(std::string_view text, std::size_t max_chars = kMaxQuotedChars);

/// Bad input from outside the program: a file that does not parse, a field
/// that is missing or out of range. The message always names where the
/// problem is (file, and line/column or field when known) and what was
/// expected, so a researcher can fix the file without reading our code.
///
/// Loaders throw this and nothing else for bad input; they never return a
/// half-loaded object. Values from the file are quoted with Excerpt; as a
/// backstop, the field is cut to kMaxQuotedChars and the problem to 1,000
/// characters here.
class InputError : public std::runtime_error {
 public:
  /// `line` and `column` are 1-based; 0 means "not applicable".
  InputError(std::string file, std::size_t line, std::size_t column, std::string field, std::string problem);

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
