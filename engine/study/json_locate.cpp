#include "engine/study/json_locate.h"

#include <charconv>
#include <string>
#include <variant>
#include <vector>

namespace intentscope::study {
namespace {

using Token = std::variant<std::string, std::size_t>;  // key or array index

std::vector<Token> Tokenize(std::string_view path) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
    } else if (path[i] == '[') {
      std::size_t index = 0;
      const auto r = std::from_chars(path.data() + i + 1, path.data() + path.size(), index);
      tokens.emplace_back(index);
      i = path.find(']', static_cast<std::size_t>(r.ptr - path.data()));
      i = i == std::string_view::npos ? path.size() : i + 1;
    } else {
      const std::size_t end = path.find_first_of(".[", i);
      const std::size_t stop = end == std::string_view::npos ? path.size() : end;
      tokens.emplace_back(std::string(path.substr(i, stop - i)));
      i = stop;
    }
  }
  return tokens;
}

class Scanner {
 public:
  explicit Scanner(std::string_view text) : s_(text) {}

  // Offset of the value at tokens[k…] starting from the value at i_, or the
  // deepest value found on the way.
  std::size_t Find(const std::vector<Token>& tokens, std::size_t k) {
    SkipSpace();
    const std::size_t here = i_;
    if (k == tokens.size() || i_ >= s_.size()) return here;
    if (const auto* index = std::get_if<std::size_t>(&tokens[k])) {
      if (s_[i_] != '[') return here;
      ++i_;
      for (std::size_t n = 0;; ++n) {
        SkipSpace();
        if (i_ >= s_.size() || s_[i_] == ']') return here;
        if (n == *index) return Find(tokens, k + 1);
        SkipValue();
        SkipSpace();
        if (i_ < s_.size() && s_[i_] == ',')
          ++i_;
        else
          return here;
      }
    }
    const std::string& key = std::get<std::string>(tokens[k]);
    if (s_[i_] != '{') return here;
    ++i_;
    while (true) {
      SkipSpace();
      if (i_ >= s_.size() || s_[i_] != '"') return here;
      const std::string name = ReadString();
      SkipSpace();
      if (i_ >= s_.size() || s_[i_] != ':') return here;
      ++i_;
      if (name == key) return Find(tokens, k + 1);
      SkipValue();
      SkipSpace();
      if (i_ < s_.size() && s_[i_] == ',')
        ++i_;
      else
        return here;
    }
  }

 private:
  void SkipSpace() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  std::string ReadString() {
    std::string out;
    ++i_;  // opening quote
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') ++i_;
      if (i_ < s_.size()) out.push_back(s_[i_++]);
    }
    ++i_;
    return out;
  }
  void SkipValue() {
    SkipSpace();
    if (i_ >= s_.size()) return;
    if (s_[i_] == '"') {
      ReadString();
      return;
    }
    if (s_[i_] == '{' || s_[i_] == '[') {
      int depth = 0;
      while (i_ < s_.size()) {
        const char c = s_[i_];
        if (c == '"') {
          ReadString();
          continue;
        }
        if (c == '{' || c == '[') ++depth;
        if (c == '}' || c == ']') --depth;
        ++i_;
        if (depth == 0) return;
      }
      return;
    }
    while (i_ < s_.size() && s_[i_] != ',' && s_[i_] != '}' && s_[i_] != ']') ++i_;
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

}  // namespace

TextPosition LocateJsonPath(std::string_view text, std::string_view path) {
  Scanner scanner(text);
  return PositionOfOffset(text, scanner.Find(Tokenize(path), 0));
}

}  // namespace intentscope::study
