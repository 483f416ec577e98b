#include "engine/common/json_file.h"

#include <limits>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"
#include "engine/common/read_file.h"

namespace intentscope {
namespace {

using nlohmann::json;

// Offset of the first '[' or '{' nested deeper than `max_depth`, or the
// text's size. Only called once the parser has found such a container, so
// the text up to it is valid JSON.
std::size_t OffsetBeyondDepth(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return text.size();
}

// Builds the value like nlohmann's own DOM parser, and also knows the JSON
// path of the value being read and how deep it is, so that every error can
// name both.
class DomBuilder final : public nlohmann::json_sax<json> {
 public:
  struct Error {
    std::size_t offset = 0;
    std::string field;
    std::string problem;
  };

  json& root() { return root_; }
  const Error& error() const { return error_; }

  bool null() override { return Add(json(nullptr)); }
  bool boolean(bool v) override { return Add(json(v)); }
  bool number_integer(number_integer_t v) override { return Add(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return Add(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return Add(json(v)); }
  bool string(string_t& v) override { return Add(json(std::move(v))); }
  bool binary(binary_t& v) override { return Add(json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return Open(json::object()); }
  bool start_array(std::size_t) override { return Open(json::array()); }
  bool key(string_t& k) override {
    key_ = std::move(k);
    return true;
  }
  bool end_object() override { return Close(); }
  bool end_array() override { return Close(); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) override {
    error_.field = PendingPath();
    if (e.id == 406) {  // out_of_range.406: a number beyond the range of a double
      error_.offset = position >= token.size() ? position - token.size() : 0;
      error_.problem = fmt::format("invalid JSON: number {} is out of the range of a double", Excerpt(token));
    } else {
      error_.offset = position == 0 ? 0 : position - 1;
      std::string what = e.what();
      if (const std::size_t at = token.size() > kMaxQuotedChars ? what.find(token) : std::string::npos;
          at != std::string::npos)
        what.replace(at, token.size(), Excerpt(token));
      error_.problem = "invalid JSON: " + what;
    }
    return false;
  }

 private:
  // The path segment of the value about to be added: its key or index.
  std::string PendingSegment() const {
    if (stack_.empty()) return "";
    const json& top = *stack_.back();
    return top.is_array() ? fmt::format("[{}]", top.size()) : key_;
  }
  std::string PendingPath() const {
    std::string path;
    for (const std::string& s : segments_) Append(path, s);
    Append(path, PendingSegment());
    return path;
  }
  static void Append(std::string& path, const std::string& segment) {
    if (!path.empty() && !segment.empty() && segment.front() != '[') path += '.';
    path += segment;
  }

  json* Insert(json&& value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(value));
      return &top.back();
    }
    json& slot = top[key_];  // a repeated key keeps the last value, as nlohmann does
    slot = std::move(value);
    return &slot;
  }
  bool Add(json&& value) {
    Insert(std::move(value));
    return true;
  }
  bool Open(json&& container) {
    if (static_cast<int>(stack_.size()) >= kMaxJsonDepth) {
      error_.field = PendingPath();
      error_.problem = fmt::format("invalid JSON: nested deeper than {} levels", kMaxJsonDepth);
      error_.offset = std::numeric_limits<std::size_t>::max();  // located by ParseJson
      return false;
    }
    std::string segment = PendingSegment();
    stack_.push_back(Insert(std::move(container)));
    segments_.push_back(std::move(segment));
    return true;
  }
  bool Close() {
    stack_.pop_back();
    segments_.pop_back();
    return true;
  }

  json root_;
  std::vector<json*> stack_;  // the open containers; a parent is not modified while its child is open
  std::vector<std::string> segments_;
  std::string key_;
  Error error_;
};

void AppendQuoted(const json& v, std::string& out) {
  if (out.size() > kMaxQuotedChars) return;
  switch (v.type()) {
    case json::value_t::string:
      out += json(Excerpt(v.get_ref<const std::string&>())).dump(-1, ' ', false, json::error_handler_t::replace);
      return;
    case json::value_t::array:
      out += '[';
      for (std::size_t i = 0; i < v.size() && out.size() <= kMaxQuotedChars; ++i) {
        if (i > 0) out += ',';
        AppendQuoted(v[i], out);
      }
      out += ']';
      return;
    case json::value_t::object: {
      out += '{';
      bool first = true;
      for (auto it = v.begin(); it != v.end() && out.size() <= kMaxQuotedChars; ++it) {
        if (!first) out += ',';
        first = false;
        AppendQuoted(json(it.key()), out);
        out += ':';
        AppendQuoted(it.value(), out);
      }
      out += '}';
      return;
    }
    default:
      out += v.dump();
  }
}

}  // namespace

TextPosition PositionOfOffset(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  TextPosition p{1, 1};
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

json ParseJson(std::string_view text, const std::string& file) {
  DomBuilder builder;
  if (!json::sax_parse(text.begin(), text.end(), &builder)) {
    const DomBuilder::Error& e = builder.error();
    const std::size_t offset =
        e.offset == std::numeric_limits<std::size_t>::max() ? OffsetBeyondDepth(text, kMaxJsonDepth) : e.offset;
    const TextPosition at = PositionOfOffset(text, offset);
    throw InputError(file, at.line, at.column, e.field, e.problem);
  }
  return std::move(builder.root());
}

json ReadJsonFile(const std::filesystem::path& file) {
  std::string text;
  ReadRegularFile(file, text, kMaxJsonFileBytes);
  return ParseJson(text, file.string());
}

std::string QuoteJson(const json& value) {
  std::string out;
  AppendQuoted(value, out);
  return Excerpt(out);
}

std::optional<std::int64_t> JsonInteger(const json& value) {
  if (value.is_number_unsigned()) {
    const std::uint64_t u = value.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return std::nullopt;
    return static_cast<std::int64_t>(u);
  }
  if (value.is_number_integer()) return value.get<std::int64_t>();
  return std::nullopt;
}

}  // namespace intentscope
