#include "engine/importers/import_result.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"
#include "engine/common/json_file.h"
#include "engine/common/read_file.h"
#include "engine/study/json_locate.h"

namespace intentscope::importers {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> SummaryLines(const ImportSummary& s) {
  std::vector<std::string> lines;
  for (const StreamSummary& st : s.streams) {
    std::string line = fmt::format("{} {}: {} rows, {} used", st.trial, st.stream, st.rows, st.used);
    if (st.invalid > 0) line += fmt::format(" ({} invalid)", st.invalid);
    if (st.dropped.empty()) {
      line += "; nothing dropped";
    } else {
      std::size_t total = 0;
      for (const DroppedRows& d : st.dropped) total += d.rows;
      line += fmt::format("; dropped {}:", total);
      for (std::size_t i = 0; i < st.dropped.size(); ++i) {
        const DroppedRows& d = st.dropped[i];
        line += fmt::format("{} {} {}", i ? "," : "", d.rows, d.reason);
        if (d.first_line > 0) line += fmt::format(" (first at line {})", d.first_line);
      }
    }
    line += fmt::format(" [{}]", st.file);
    lines.push_back(std::move(line));
  }
  for (const ObjectSummary& o : s.objects) {
    std::string line = fmt::format("object {}: {}, box from {}, moved {:.1f} mm", o.id, o.role, o.box, o.moved * 1e3);
    if (!o.note.empty()) line += "; " + o.note;
    lines.push_back(std::move(line));
  }
  for (const GraspSummary& g : s.grasps) {
    std::string line = fmt::format(
        "grasp {}: the {} hand holds {} from {:.3f} to {:.3f} s, leaves it at {:.3f} s; "
        "place target {}; labeled: pick {}, place {}",
        g.trial, ToString(g.hand), g.object, g.start, g.release, g.hand_left,
        g.place_target.empty() ? "none" : g.place_target, g.labeled_pick ? "yes" : "no",
        g.labeled_place ? "yes" : "no");
    if (!g.note.empty()) line += " (" + g.note + ")";
    lines.push_back(std::move(line));
  }
  for (const std::string& n : s.notes) lines.push_back(n);
  lines.push_back(fmt::format("{} trial{}, {} frames, {} label segment{}{}", s.trials, s.trials == 1 ? "" : "s",
                              s.frames, s.segments, s.segments == 1 ? "" : "s",
                              s.labels_derived ? " (derived: " + s.labels_rule + ")" : std::string()));
  return lines;
}

std::optional<ImportRecord> ReadImportRecord(const fs::path& study_dir) {
  const fs::path path = study_dir / kImportRecordFileName;
  if (!fs::exists(path)) return std::nullopt;
  const std::string file = path.string();
  std::string text;
  ReadRegularFile(path, text, kMaxJsonFileBytes);
  const json j = ParseJson(text, file);
  auto fail = [&](const std::string& field, const std::string& problem) {
    const TextPosition at = study::LocateJsonPath(text, field);
    throw InputError(file, at.line, at.column, field, problem);
  };
  auto string = [&](const json& obj, const std::string& parent, const char* key) {
    const auto it = obj.find(key);
    const std::string field = parent.empty() ? key : parent + "." + key;
    if (it == obj.end()) fail(field, fmt::format("missing field '{}'", key));
    if (!it->is_string()) fail(field, "expected a string");
    return it->get<std::string>();
  };
  auto boolean = [&](const json& obj, const std::string& parent, const char* key) {
    const auto it = obj.find(key);
    const std::string field = parent.empty() ? key : parent + "." + key;
    if (it == obj.end()) fail(field, fmt::format("missing field '{}'", key));
    if (!it->is_boolean()) fail(field, "expected true or false");
    return it->get<bool>();
  };
  if (!j.is_object()) fail("", "expected a JSON object");
  if (string(j, "", "format") != "intentscope-import") fail("format", "expected \"intentscope-import\"");
  if (!j.contains("schema_version") || j.at("schema_version") != 1)
    fail("schema_version", "unknown schema version (this build reads 1)");
  ImportRecord r;
  r.format = string(j, "", "importer");
  r.source = string(j, "", "source");
  r.created = string(j, "", "created");
  r.engine_version = string(j, "", "engine_version");
  if (!j.contains("labels") || !j.at("labels").is_object()) fail("labels", "missing object 'labels'");
  const json& labels = j.at("labels");
  r.labels_derived = boolean(labels, "labels", "derived");
  r.labels_rule = string(labels, "labels", "rule");
  r.labels_sha256 = string(labels, "labels", "sha256");
  r.place_intentions = boolean(j, "", "place_intentions");
  auto strings = [&](const char* key, std::vector<std::string>& into) {
    if (!j.contains(key)) return;
    const json& list = j.at(key);
    if (!list.is_array()) fail(key, "expected an array of strings");
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_string()) fail(fmt::format("{}[{}]", key, i), "expected a string");
      into.push_back(list[i].get<std::string>());
    }
  };
  strings("notes", r.notes);
  strings("summary", r.summary);
  return r;
}

}  // namespace intentscope::importers
