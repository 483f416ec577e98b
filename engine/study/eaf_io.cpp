// ELAN EAF 3.0 export and import of a trial's labels (eaf_io.h).
//
// The reader is a small strict XML parser for what an EAF file contains
// (elements, attributes, character data, entity and character references,
// CDATA, comments, processing instructions; no DTD). The engine has no XML
// library among its dependencies (Qt's reader is off limits to the engine,
// nlohmann_json is JSON only), and this subset is a few hundred lines, so
// adding one was not worth a new Debian package.

#include "engine/study/eaf_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "engine/common/input_error.h"
#include "engine/common/read_file.h"
#include "engine/common/utc_time.h"
#include "engine/study/csv_cells.h"
#include "engine/study/study_files.h"

namespace intentscope::study {
namespace {

constexpr const char* kTypeId = "intentscope-segment";
constexpr const char* kTrialProperty = "intentscope_trial";
constexpr const char* kOriginProperty = "intentscope_time_origin";

// ---------------------------------------------------------------- writing --

void AppendEscaped(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\t':
        out += "&#9;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        out += c;
    }
  }
}

std::string Esc(std::string_view text) {
  std::string out;
  AppendEscaped(out, text);
  return out;
}

std::string MimeType(std::string_view url) {
  const auto dot = url.rfind('.');
  std::string ext = dot == std::string_view::npos ? "" : std::string(url.substr(dot + 1));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "mp4" || ext == "m4v") return "video/mp4";
  if (ext == "mpg" || ext == "mpeg") return "video/mpeg";
  if (ext == "mov") return "video/quicktime";
  if (ext == "wav") return "audio/x-wav";
  return "unknown";
}

std::int64_t ToMs(double t, double t0) { return std::max<std::int64_t>(0, std::llround((t - t0) * 1000.0)); }

// ---------------------------------------------------------------- reading --

struct XmlAttr {
  std::string name;
  std::string value;
  std::size_t offset = 0;  // of the attribute name
};

struct XmlElement {
  std::string name;
  std::vector<XmlAttr> attrs;
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string text;        // concatenated character data directly inside
  std::size_t offset = 0;  // of the '<'

  const XmlAttr* Attr(std::string_view n) const {
    for (const XmlAttr& a : attrs)
      if (a.name == n) return &a;
    return nullptr;
  }
};

class Xml {
 public:
  Xml(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  [[noreturn]] void Fail(std::size_t offset, const std::string& field, const std::string& problem) const {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) {
        ++column;  // count characters, not UTF-8 continuation bytes
      }
    }
    throw InputError(file_, line, column, field, problem);
  }

  std::unique_ptr<XmlElement> ParseDocument() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    SkipMisc(true);
    if (pos_ >= text_.size() || text_[pos_] != '<') Fail(pos_, "", "expected the root element <ANNOTATION_DOCUMENT>");
    auto root = ParseElement(0);
    SkipMisc(false);
    if (pos_ < text_.size()) Fail(pos_, "", "unexpected content after the root element");
    return root;
  }

 private:
  bool StartsWith(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
  static bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  static bool IsNameChar(char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isalnum(u) || c == '_' || c == ':' || c == '-' || c == '.' || u >= 0x80;
  }
  void SkipSpace() {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) ++pos_;
  }

  // Whitespace, comments and processing instructions outside the root; the
  // XML declaration is checked for its encoding.
  void SkipMisc(bool prolog) {
    for (;;) {
      SkipSpace();
      if (StartsWith("<!--")) {
        SkipComment();
      } else if (StartsWith("<?")) {
        const std::size_t start = pos_;
        const std::size_t end = text_.find("?>", pos_ + 2);
        if (end == std::string_view::npos) Fail(start, "", "unterminated processing instruction");
        const std::string_view pi = text_.substr(pos_ + 2, end - pos_ - 2);
        if (prolog && pi.substr(0, 4) == "xml ") {
          const auto enc = pi.find("encoding");
          if (enc != std::string_view::npos) {
            const auto q = pi.find_first_of("\"'", enc);
            const auto q2 = q == std::string_view::npos ? q : pi.find(pi[q], q + 1);
            std::string value(q2 == std::string_view::npos ? std::string_view{} : pi.substr(q + 1, q2 - q - 1));
            std::transform(value.begin(), value.end(), value.begin(),
                           [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
            if (value != "UTF-8" && value != "UTF8")
              Fail(start, "encoding", fmt::format("unsupported encoding '{}' (expected UTF-8)", value));
          }
        }
        pos_ = end + 2;
      } else if (StartsWith("<!")) {
        Fail(pos_, "DOCTYPE", "document type declarations are not supported in an EAF file");
      } else {
        return;
      }
    }
  }

  void SkipComment() {
    const std::size_t end = text_.find("-->", pos_ + 4);
    if (end == std::string_view::npos) Fail(pos_, "", "unterminated comment");
    pos_ = end + 3;
  }

  std::string ParseName(const char* what) {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && IsNameChar(text_[pos_])) ++pos_;
    if (pos_ == start) Fail(start, "", fmt::format("expected {} name", what));
    return std::string(text_.substr(start, pos_ - start));
  }

  static void AppendUtf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  // At '&': appends the referenced character(s) and moves past the ';'.
  void ParseReference(std::string& out, const std::string& field) {
    const std::size_t start = pos_;
    const std::size_t semi = text_.find(';', pos_);
    if (semi == std::string_view::npos || semi - pos_ > 12)
      Fail(start, field, "'&' that starts no entity reference (write &amp;)");
    const std::string_view name = text_.substr(pos_ + 1, semi - pos_ - 1);
    pos_ = semi + 1;
    if (name == "lt")
      out += '<';
    else if (name == "gt")
      out += '>';
    else if (name == "amp")
      out += '&';
    else if (name == "quot")
      out += '"';
    else if (name == "apos")
      out += '\'';
    else if (name.size() >= 2 && name[0] == '#') {
      const bool hex = name[1] == 'x';
      const std::string_view digits = name.substr(hex ? 2 : 1);
      std::uint32_t cp = 0;
      bool ok = !digits.empty();
      for (const char c : digits) {
        int d = -1;
        if (c >= '0' && c <= '9')
          d = c - '0';
        else if (hex && c >= 'a' && c <= 'f')
          d = c - 'a' + 10;
        else if (hex && c >= 'A' && c <= 'F')
          d = c - 'A' + 10;
        if (d < 0 || cp > 0x10FFFF) {
          ok = false;
          break;
        }
        cp = cp * (hex ? 16 : 10) + static_cast<std::uint32_t>(d);
      }
      if (!ok || cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        Fail(start, field, fmt::format("invalid character reference '&{};'", name));
      AppendUtf8(out, cp);
    } else {
      Fail(start, field, fmt::format("unknown entity '&{};'", name));
    }
  }

  std::unique_ptr<XmlElement> ParseElement(int depth) {
    if (depth > 32) Fail(pos_, "", "elements nested too deeply");
    auto element = std::make_unique<XmlElement>();
    element->offset = pos_;
    ++pos_;  // '<'
    element->name = ParseName("an element");
    for (;;) {
      const std::size_t before = pos_;
      SkipSpace();
      if (pos_ >= text_.size()) Fail(element->offset, element->name, "unterminated start tag");
      if (StartsWith("/>")) {
        pos_ += 2;
        return element;
      }
      if (text_[pos_] == '>') {
        ++pos_;
        break;
      }
      if (pos_ == before) Fail(pos_, element->name, "expected whitespace before an attribute");
      XmlAttr attr;
      attr.offset = pos_;
      attr.name = ParseName("an attribute");
      if (element->Attr(attr.name)) Fail(attr.offset, attr.name, fmt::format("duplicate attribute {}", attr.name));
      SkipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '=') Fail(pos_, attr.name, "expected '=' after the attribute name");
      ++pos_;
      SkipSpace();
      if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\''))
        Fail(pos_, attr.name, "expected a quoted attribute value");
      const char quote = text_[pos_++];
      for (;;) {
        if (pos_ >= text_.size()) Fail(attr.offset, attr.name, "unterminated attribute value");
        const char c = text_[pos_];
        if (c == quote) {
          ++pos_;
          break;
        }
        if (c == '<') Fail(pos_, attr.name, "'<' in an attribute value (write &lt;)");
        if (c == '&') {
          ParseReference(attr.value, attr.name);
        } else {
          attr.value += IsSpace(c) ? ' ' : c;  // attribute-value normalization
          ++pos_;
        }
      }
      element->attrs.push_back(std::move(attr));
    }
    // Content.
    for (;;) {
      if (pos_ >= text_.size())
        Fail(element->offset, element->name, fmt::format("element <{}> is not closed", element->name));
      if (StartsWith("</")) {
        const std::size_t at = pos_;
        pos_ += 2;
        const std::string name = ParseName("an end tag");
        SkipSpace();
        if (name != element->name)
          Fail(at, name, fmt::format("end tag </{}> does not match <{}>", name, element->name));
        if (pos_ >= text_.size() || text_[pos_] != '>') Fail(at, name, "expected '>'");
        ++pos_;
        return element;
      }
      if (StartsWith("<!--")) {
        SkipComment();
      } else if (StartsWith("<![CDATA[")) {
        const std::size_t end = text_.find("]]>", pos_ + 9);
        if (end == std::string_view::npos) Fail(pos_, element->name, "unterminated CDATA section");
        element->text += text_.substr(pos_ + 9, end - pos_ - 9);
        pos_ = end + 3;
      } else if (StartsWith("<?")) {
        const std::size_t end = text_.find("?>", pos_ + 2);
        if (end == std::string_view::npos) Fail(pos_, "", "unterminated processing instruction");
        pos_ = end + 2;
      } else if (StartsWith("<!")) {
        Fail(pos_, element->name, "unexpected markup declaration");
      } else if (text_[pos_] == '<') {
        element->children.push_back(ParseElement(depth + 1));
      } else if (text_[pos_] == '&') {
        ParseReference(element->text, element->name);
      } else {
        element->text += text_[pos_++];
      }
    }
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

std::string_view Trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Nearest frame time when within half a millisecond (the export rounding).
double SnapToFrame(const Trial& trial, double t) {
  const auto& time = trial.time;
  const auto it = std::lower_bound(time.begin(), time.end(), t);
  double best = t;
  double best_distance = 0.5e-3 + 1e-9;
  for (auto k = it == time.begin() ? it : it - 1; k != time.end() && k <= it; ++k) {
    const double d = std::abs(*k - t);
    if (d <= best_distance) {
      best_distance = d;
      best = *k;
    }
  }
  return best;
}

}  // namespace

std::string LabelsToEaf(const Labels& labels, const Study& study, std::string_view trial_id,
                        const EafExportOptions& options) {
  const Trial* trial = study.FindTrial(trial_id);
  if (trial == nullptr || trial->time.empty())
    throw std::invalid_argument(fmt::format("LabelsToEaf: no trial '{}' in the study", trial_id));
  const double t0 = trial->time.front();

  struct Annotation {
    const Segment* segment;
    std::int64_t start_ms, end_ms;
    std::size_t start_slot = 0, end_slot = 0;
  };
  std::array<std::vector<Annotation>, 2> tiers;
  for (const Segment& s : labels) {
    if (s.trial != trial_id) continue;
    if (!std::isfinite(s.start) || !std::isfinite(s.end))
      throw std::invalid_argument(fmt::format("LabelsToEaf: segment of trial '{}' has non-finite times", trial_id));
    Annotation a{&s, ToMs(s.start, t0), ToMs(s.end, t0)};
    if (a.start_ms >= a.end_ms)
      throw std::invalid_argument(
          fmt::format("LabelsToEaf: {} {} segment of trial '{}' at {} s is shorter than 1 ms in ELAN", ToString(s.hand),
                      ToString(s.phase), trial_id, s.start));
    tiers[Index(s.hand)].push_back(a);
  }
  // Time slots, numbered in time order as ELAN numbers them.
  struct Slot {
    std::int64_t ms;
    Annotation* annotation;
    bool is_end;
  };
  std::vector<Slot> slots;
  for (auto& tier : tiers) {
    std::stable_sort(tier.begin(), tier.end(),
                     [](const Annotation& a, const Annotation& b) { return a.start_ms < b.start_ms; });
    for (std::size_t k = 1; k < tier.size(); ++k)
      if (tier[k].start_ms < tier[k - 1].end_ms)
        throw std::invalid_argument(
            fmt::format("LabelsToEaf: {} segments of trial '{}' overlap at {} s (an ELAN tier cannot hold "
                        "overlapping annotations)",
                        ToString(tier[k].segment->hand), trial_id, tier[k].segment->start));
    for (Annotation& a : tier) {
      slots.push_back({a.start_ms, &a, false});
      slots.push_back({a.end_ms, &a, true});
    }
  }
  std::stable_sort(slots.begin(), slots.end(), [](const Slot& a, const Slot& b) { return a.ms < b.ms; });
  for (std::size_t k = 0; k < slots.size(); ++k)
    (slots[k].is_end ? slots[k].annotation->end_slot : slots[k].annotation->start_slot) = k + 1;
  const std::size_t annotation_count = tiers[0].size() + tiers[1].size();

  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<ANNOTATION_DOCUMENT AUTHOR=\"{}\" DATE=\"{}\" FORMAT=\"3.0\" VERSION=\"3.0\" "
      "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      "xsi:noNamespaceSchemaLocation=\"http://www.mpi.nl/tools/elan/EAFv3.0.xsd\">\n",
      Esc(options.author), Esc(options.date.empty() ? UtcNowIso8601("+00:00") : options.date));
  out += "    <HEADER MEDIA_FILE=\"\" TIME_UNITS=\"milliseconds\">\n";
  if (!options.media_url.empty())
    out += fmt::format("        <MEDIA_DESCRIPTOR MEDIA_URL=\"{}\" MIME_TYPE=\"{}\"/>\n", Esc(options.media_url),
                       MimeType(options.media_url));
  std::string origin;
  AppendDecimal(origin, t0);
  out += fmt::format("        <PROPERTY NAME=\"{}\">{}</PROPERTY>\n", kTrialProperty, Esc(trial_id));
  out += fmt::format("        <PROPERTY NAME=\"{}\">{}</PROPERTY>\n", kOriginProperty, origin);
  out += fmt::format("        <PROPERTY NAME=\"lastUsedAnnotationId\">{}</PROPERTY>\n", annotation_count);
  out += "    </HEADER>\n";
  if (slots.empty()) {
    out += "    <TIME_ORDER/>\n";
  } else {
    out += "    <TIME_ORDER>\n";
    for (std::size_t k = 0; k < slots.size(); ++k)
      out += fmt::format("        <TIME_SLOT TIME_SLOT_ID=\"ts{}\" TIME_VALUE=\"{}\"/>\n", k + 1, slots[k].ms);
    out += "    </TIME_ORDER>\n";
  }
  std::size_t annotation_id = 0;
  for (const Hand hand : kBothHands) {
    const auto& tier = tiers[Index(hand)];
    const std::string head = fmt::format("    <TIER LINGUISTIC_TYPE_REF=\"{}\" PARTICIPANT=\"{}\" TIER_ID=\"{}\"",
                                         kTypeId, Esc(trial->info.participant), ToString(hand));
    if (tier.empty()) {
      out += head + "/>\n";
      continue;
    }
    out += head + ">\n";
    for (const Annotation& a : tier) {
      out += "        <ANNOTATION>\n";
      out += fmt::format(
          "            <ALIGNABLE_ANNOTATION ANNOTATION_ID=\"a{}\" TIME_SLOT_REF1=\"ts{}\" "
          "TIME_SLOT_REF2=\"ts{}\">\n",
          ++annotation_id, a.start_slot, a.end_slot);
      out += fmt::format("                <ANNOTATION_VALUE>{} {}</ANNOTATION_VALUE>\n", ToString(a.segment->phase),
                         Esc(a.segment->target));
      out += "            </ALIGNABLE_ANNOTATION>\n";
      out += "        </ANNOTATION>\n";
    }
    out += "    </TIER>\n";
  }
  out += fmt::format(
      "    <LINGUISTIC_TYPE CONTROLLED_VOCABULARY_REF=\"{0}\" GRAPHIC_REFERENCES=\"false\" "
      "LINGUISTIC_TYPE_ID=\"{0}\" TIME_ALIGNABLE=\"true\"/>\n",
      kTypeId);
  out +=
      "    <LANGUAGE LANG_DEF=\"http://cdb.iso.org/lg/CDB-00130975-001\" LANG_ID=\"und\" "
      "LANG_LABEL=\"undetermined (und)\"/>\n";
  out +=
      "    <CONSTRAINT DESCRIPTION=\"Time subdivision of parent annotation's time interval, "
      "no time gaps allowed within this interval\" STEREOTYPE=\"Time_Subdivision\"/>\n";
  out +=
      "    <CONSTRAINT DESCRIPTION=\"Symbolic subdivision of a parent annotation. "
      "Annotations refering to the same parent are ordered\" "
      "STEREOTYPE=\"Symbolic_Subdivision\"/>\n";
  out +=
      "    <CONSTRAINT DESCRIPTION=\"1-1 association with a parent annotation\" "
      "STEREOTYPE=\"Symbolic_Association\"/>\n";
  out +=
      "    <CONSTRAINT DESCRIPTION=\"Time alignable annotations within the parent "
      "annotation's time interval, gaps are allowed\" STEREOTYPE=\"Included_In\"/>\n";
  out += fmt::format("    <CONTROLLED_VOCABULARY CV_ID=\"{}\">\n", kTypeId);
  out +=
      "        <DESCRIPTION LANG_REF=\"und\">Intentscope segment: &lt;phase&gt; "
      "&lt;target&gt;</DESCRIPTION>\n";
  std::size_t entry = 0;
  auto add_entry = [&](Phase phase, const scene::SceneObject& object) {
    const std::string description =
        object.kind == scene::ObjectKind::kHand
            ? fmt::format("hand-over to the {} gripper (on the {} tier only)", ToString(*object.hand),
                          ToString(Other(*object.hand)))
            : fmt::format("{} the {}", ToString(phase), phase == Phase::kPick ? "pickable" : "placeable");
    out += fmt::format("        <CV_ENTRY_ML CVE_ID=\"cveid{}\">\n", ++entry);
    out += fmt::format("            <CVE_VALUE DESCRIPTION=\"{}\" LANG_REF=\"und\">{} {}</CVE_VALUE>\n",
                       Esc(description), ToString(phase), Esc(object.id));
    out += "        </CV_ENTRY_ML>\n";
  };
  for (const std::size_t i : study.scene.pickables()) add_entry(Phase::kPick, study.scene.object(i));
  for (const std::size_t i : study.scene.placeables()) add_entry(Phase::kPlace, study.scene.object(i));
  for (const Hand hand : kBothHands)
    if (const auto i = study.scene.HandIndex(hand)) add_entry(Phase::kPlace, study.scene.object(*i));
  out += "    </CONTROLLED_VOCABULARY>\n";
  out += "</ANNOTATION_DOCUMENT>\n";
  return out;
}

Labels LabelsFromEaf(std::string_view text, const Study& study, std::string_view trial_id, const std::string& file) {
  Xml xml(text, file);
  const std::unique_ptr<XmlElement> root = xml.ParseDocument();
  if (root->name != "ANNOTATION_DOCUMENT")
    xml.Fail(root->offset, root->name, fmt::format("root element <{}> (expected <ANNOTATION_DOCUMENT>)", root->name));

  // Header: time units and the trial property.
  std::string property_trial;
  const XmlElement* property_element = nullptr;
  struct TimeSlot {
    std::string id;
    bool has_value;
    std::int64_t ms;
  };
  std::vector<TimeSlot> slots;
  std::vector<const XmlElement*> tier_elements;
  for (const auto& child : root->children) {
    if (child->name == "HEADER") {
      if (const XmlAttr* units = child->Attr("TIME_UNITS"); units && units->value != "milliseconds")
        xml.Fail(units->offset, "TIME_UNITS", fmt::format("time units '{}' (expected milliseconds)", units->value));
      for (const auto& p : child->children)
        if (p->name == "PROPERTY")
          if (const XmlAttr* name = p->Attr("NAME"); name && name->value == kTrialProperty) {
            property_trial = std::string(Trim(p->text));
            property_element = p.get();
          }
    } else if (child->name == "TIME_ORDER") {
      for (const auto& s : child->children) {
        if (s->name != "TIME_SLOT") continue;
        const XmlAttr* id = s->Attr("TIME_SLOT_ID");
        if (!id) xml.Fail(s->offset, "TIME_SLOT_ID", "TIME_SLOT without TIME_SLOT_ID");
        for (const TimeSlot& other : slots)
          if (other.id == id->value)
            xml.Fail(id->offset, "TIME_SLOT_ID", fmt::format("duplicate time slot id '{}'", id->value));
        TimeSlot slot{id->value, false, 0};
        if (const XmlAttr* value = s->Attr("TIME_VALUE")) {
          const std::string_view v = Trim(value->value);
          bool ok = !v.empty() && v.size() <= 15;
          std::int64_t ms = 0;
          for (const char c : v) {
            if (c < '0' || c > '9') ok = false;
            ms = ms * 10 + (c - '0');
          }
          if (!ok)
            xml.Fail(value->offset, "TIME_VALUE",
                     fmt::format("time value '{}' (expected a non-negative integer of "
                                 "milliseconds)",
                                 value->value));
          slot.has_value = true;
          slot.ms = ms;
        }
        slots.push_back(std::move(slot));
      }
    } else if (child->name == "TIER") {
      tier_elements.push_back(child.get());
    }
  }

  // The trial.
  std::string trial_name(trial_id);
  if (trial_name.empty()) {
    if (!property_element)
      xml.Fail(root->offset, kTrialProperty,
               fmt::format("no trial given and no HEADER PROPERTY NAME=\"{}\" naming it", kTrialProperty));
    trial_name = property_trial;
  } else if (property_element && property_trial != trial_name) {
    xml.Fail(property_element->offset, kTrialProperty,
             fmt::format("the file is for trial '{}', not '{}'", property_trial, trial_name));
  }
  const Trial* trial = study.FindTrial(trial_name);
  if (trial == nullptr || trial->time.empty()) {
    if (!trial_id.empty())  // the caller's argument, not a place in the file
      throw InputError(file, 0, 0, "trial", fmt::format("no trial '{}' in the study", trial_name));
    xml.Fail(property_element->offset, kTrialProperty, fmt::format("no trial '{}' in the study", trial_name));
  }
  const double t0 = trial->time.front();

  struct Read {
    Segment segment;
    std::size_t offset;
  };
  std::vector<Read> reads;
  bool seen[2] = {false, false};
  for (const XmlElement* tier : tier_elements) {
    const XmlAttr* id = tier->Attr("TIER_ID");
    if (!id) xml.Fail(tier->offset, "TIER_ID", "TIER without TIER_ID");
    const auto hand = ParseHand(id->value);
    if (!hand)
      xml.Fail(id->offset, "TIER_ID",
               fmt::format("unknown tier '{}' (expected the hand tiers left and right)", id->value));
    if (seen[Index(*hand)]) xml.Fail(id->offset, "TIER_ID", fmt::format("tier '{}' appears twice", id->value));
    seen[Index(*hand)] = true;
    std::vector<Read> tier_reads;
    for (const auto& annotation : tier->children) {
      if (annotation->name != "ANNOTATION") continue;
      const XmlElement* a = nullptr;
      for (const auto& inner : annotation->children) {
        if (inner->name == "ALIGNABLE_ANNOTATION") {
          a = inner.get();
        } else if (inner->name == "REF_ANNOTATION") {
          xml.Fail(inner->offset, inner->name,
                   fmt::format("REF_ANNOTATION on tier '{}' (expected time-aligned "
                               "ALIGNABLE_ANNOTATION)",
                               id->value));
        }
      }
      if (!a) xml.Fail(annotation->offset, "ANNOTATION", "ANNOTATION without ALIGNABLE_ANNOTATION");
      double times[2] = {0.0, 0.0};
      for (int k = 0; k < 2; ++k) {
        const char* ref_name = k == 0 ? "TIME_SLOT_REF1" : "TIME_SLOT_REF2";
        const XmlAttr* ref = a->Attr(ref_name);
        if (!ref) xml.Fail(a->offset, ref_name, fmt::format("missing attribute {}", ref_name));
        const auto slot =
            std::find_if(slots.begin(), slots.end(), [&](const TimeSlot& s) { return s.id == ref->value; });
        if (slot == slots.end())
          xml.Fail(ref->offset, ref_name, fmt::format("no time slot '{}' in TIME_ORDER", ref->value));
        if (!slot->has_value)
          xml.Fail(ref->offset, ref_name, fmt::format("time slot '{}' has no TIME_VALUE", ref->value));
        times[k] = SnapToFrame(*trial, t0 + static_cast<double>(slot->ms) / 1000.0);
      }
      const XmlElement* value = nullptr;
      for (const auto& inner : a->children)
        if (inner->name == "ANNOTATION_VALUE") value = inner.get();
      if (!value) xml.Fail(a->offset, "ANNOTATION_VALUE", "missing ANNOTATION_VALUE");
      const std::string_view v = Trim(value->text);
      const auto space = v.find_first_of(" \t\n\r");
      const auto phase = ParsePhase(v.substr(0, space));
      const std::string_view target = space == std::string_view::npos ? std::string_view{} : Trim(v.substr(space));
      if (!phase || target.empty())
        xml.Fail(value->offset, "ANNOTATION_VALUE",
                 fmt::format("value '{}' (expected '<pick|place> <target>', e.g. 'pick a3')", v));
      Segment s{trial_name, *hand, *phase, times[0], times[1], std::string(target)};
      if (!IsValidTarget(study.scene, s.target, s.hand, s.phase))
        xml.Fail(value->offset, "ANNOTATION_VALUE",
                 fmt::format("unknown target '{}' (expected {})", s.target,
                             s.phase == Phase::kPick ? "a pickable object of the scene"
                                                     : "a placeable object of the scene or the other hand's gripper"));
      constexpr double kTolerance = 1e-6;
      if (s.end > trial->time.back() + kTolerance)
        xml.Fail(a->offset, "TIME_SLOT_REF2",
                 fmt::format("end {} s is after the trial's last frame at {} s", s.end, trial->time.back()));
      if (!(s.start < s.end))
        xml.Fail(a->offset, "TIME_SLOT_REF2",
                 fmt::format("end {} s is not after start {} s (a segment needs start < end)", s.end, s.start));
      tier_reads.push_back({std::move(s), a->offset});
    }
    std::stable_sort(tier_reads.begin(), tier_reads.end(),
                     [](const Read& a, const Read& b) { return a.segment.start < b.segment.start; });
    for (std::size_t k = 1; k < tier_reads.size(); ++k)
      if (tier_reads[k].segment.start < tier_reads[k - 1].segment.end - 1e-9)
        xml.Fail(tier_reads[k].offset, "ALIGNABLE_ANNOTATION",
                 fmt::format("annotation at {} s overlaps the previous one of tier '{}' (ending "
                             "at {} s)",
                             tier_reads[k].segment.start, id->value, tier_reads[k - 1].segment.end));
    for (Read& r : tier_reads) reads.push_back(std::move(r));
  }
  std::stable_sort(reads.begin(), reads.end(), [](const Read& a, const Read& b) {
    if (a.segment.start != b.segment.start) return a.segment.start < b.segment.start;
    if (a.segment.end != b.segment.end) return a.segment.end < b.segment.end;
    return Index(a.segment.hand) < Index(b.segment.hand);
  });
  Labels labels;
  labels.reserve(reads.size());
  for (Read& r : reads) labels.push_back(std::move(r.segment));
  return labels;
}

Labels LabelsFromEafFile(const std::filesystem::path& path, const Study& study, std::string_view trial) {
  std::string text;
  ReadRegularFile(path, text, kMaxTextFileBytes);
  return LabelsFromEaf(text, study, trial, path.string());
}

}  // namespace intentscope::study
