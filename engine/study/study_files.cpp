#include "engine/study/study_files.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <system_error>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::study::detail {

namespace fs = std::filesystem;

void ReadWholeFile(const fs::path& path, std::string& out) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw InputError(path.string(), 0, 0, "",
                     fmt::format("cannot open file: {}",
                                 std::error_code(errno, std::generic_category()).message()));
  }
  // One read into a buffer of the file's size (reused across files).
  out.clear();
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    if (size > 0) {
      out.resize(static_cast<std::size_t>(size));
      out.resize(std::fread(out.data(), 1, out.size(), f));
    }
  }
  char chunk[1 << 12];  // whatever the size did not cover (a growing or special file)
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0;) out.append(chunk, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw InputError(path.string(), 0, 0, "", "read error");
}

std::vector<ColumnSpec> GazeLayout() {
  std::vector<ColumnSpec> c;
  for (int i = 0; i < 8; ++i) {
    const CellKind kind = i == 0 ? CellKind::kTime
                          : i == 1 ? CellKind::kBool
                          : i >= 5 ? CellKind::kGazeDirection
                                   : CellKind::kNumber;
    c.push_back({kGazeColumns[i], kind});
  }
  return c;
}

std::vector<ColumnSpec> HeadLayout() {
  std::vector<ColumnSpec> c{{"t", CellKind::kTime}};
  for (const char* s : kPoseSuffixes) c.push_back({s, CellKind::kNumber});
  return c;
}

std::vector<ColumnSpec> HandsLayout() {
  std::vector<ColumnSpec> c{{"t", CellKind::kTime}};
  for (Hand h : kBothHands) {
    const std::string p = std::string(ToString(h)) + "_";
    c.push_back({p + "valid", CellKind::kBool});
    c.push_back({p + "trigger", CellKind::kBool});
    for (const char* s : kPoseSuffixes) c.push_back({p + s, CellKind::kNumber});
  }
  return c;
}

std::vector<ColumnSpec> ObjectsLayout(const std::vector<std::string_view>& header,
                                      const scene::Scene& scene, const std::string& file,
                                      std::vector<std::string>& object_ids) {
  object_ids.clear();
  for (std::size_t col = 0; col < header.size(); ++col) {
    const std::string_view name = header[col];
    if (name == "t") continue;
    const std::size_t us = name.rfind('_');
    bool known_suffix = false;
    if (us != std::string_view::npos)
      for (const char* s : kPoseSuffixes) known_suffix |= name.substr(us + 1) == s;
    if (!known_suffix || !scene.IndexOf(name.substr(0, us))) {
      throw InputError(file, 1, col + 1, std::string(name),
                       fmt::format("unknown column '{}' (expected t and <scene object id>_x, _y, "
                                   "_z, _qw, _qx, _qy, _qz)",
                                   name));
    }
    const std::string id(name.substr(0, us));
    if (std::find(object_ids.begin(), object_ids.end(), id) == object_ids.end())
      object_ids.push_back(id);
  }
  std::vector<ColumnSpec> c{{"t", CellKind::kTime}};
  for (const std::string& id : object_ids)
    for (const char* s : kPoseSuffixes) c.push_back({id + "_" + s, CellKind::kNumber});
  return c;
}

bool UsableAsFileName(const std::string& id) {
  return !id.empty() && id != "." && id != ".." && id.find_first_of("/\\\n\r\t,\"") == std::string::npos;
}

}  // namespace intentscope::study::detail
