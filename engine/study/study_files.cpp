#include "engine/study/study_files.h"

#include <algorithm>
#include <system_error>

#include <fmt/format.h>

#include "engine/common/input_error.h"
#include "engine/study/study_io.h"

namespace intentscope::study::detail {

namespace fs = std::filesystem;

bool InsideFolder(const fs::path& root, const fs::path& relative) {
  // Walking down from `root` component by component costs a few lstat calls;
  // only a path through a symlink or ".." needs resolving whole.
  std::error_code ec;
  fs::path at = root;
  bool plain = !relative.is_absolute();
  for (const fs::path& part : relative) {
    if (!plain) break;
    if (part == "." || part.empty()) continue;
    at /= part;
    const fs::file_status st = fs::symlink_status(at, ec);
    if (ec || !fs::exists(st)) return true;  // missing: reported when it is opened
    plain = part != ".." && !fs::is_symlink(st);
  }
  if (plain) return true;
  // weakly_canonical resolves the part that exists, so a file still to be
  // written under a symlinked folder is judged by where it would land.
  const fs::path real = fs::weakly_canonical(root / relative, ec);
  if (ec) return true;
  const fs::path rel = real.lexically_relative(root);
  return !rel.empty() && *rel.begin() != "..";
}

namespace {

// x, y, z are positions; qw … qz a quaternion.
ColumnSpec PoseColumn(std::string name, std::size_t suffix) {
  return {std::move(name), CellKind::kNumber, suffix < 3 ? scene::kMaxAbsCoordinate : kMaxAbsUnitComponent};
}

}  // namespace

std::vector<ColumnSpec> GazeLayout() {
  std::vector<ColumnSpec> c;
  for (int i = 0; i < 8; ++i) {
    const CellKind kind = i == 0   ? CellKind::kTime
                          : i == 1 ? CellKind::kBool
                          : i >= 5 ? CellKind::kGazeDirection
                                   : CellKind::kNumber;
    const double limit = i == 0 ? kMaxAbsTime : i >= 5 ? kMaxAbsUnitComponent : scene::kMaxAbsCoordinate;
    c.push_back({kGazeColumns[i], kind, limit});
  }
  return c;
}

std::vector<ColumnSpec> HeadLayout() {
  std::vector<ColumnSpec> c{{"t", CellKind::kTime, kMaxAbsTime}};
  for (std::size_t k = 0; k < 7; ++k) c.push_back(PoseColumn(kPoseSuffixes[k], k));
  return c;
}

std::vector<ColumnSpec> HandsLayout() {
  std::vector<ColumnSpec> c{{"t", CellKind::kTime, kMaxAbsTime}};
  for (Hand h : kBothHands) {
    const std::string p = std::string(ToString(h)) + "_";
    c.push_back({p + "valid", CellKind::kBool});
    c.push_back({p + "trigger", CellKind::kBool});
    for (std::size_t k = 0; k < 7; ++k) c.push_back(PoseColumn(p + kPoseSuffixes[k], k));
  }
  return c;
}

std::vector<ColumnSpec> ObjectsLayout(const std::vector<std::string_view>& header, const scene::Scene& scene,
                                      const std::string& file, std::vector<std::string>& object_ids) {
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
                                   Excerpt(name)));
    }
    const std::string id(name.substr(0, us));
    if (std::find(object_ids.begin(), object_ids.end(), id) == object_ids.end()) object_ids.push_back(id);
  }
  std::vector<ColumnSpec> c{{"t", CellKind::kTime, kMaxAbsTime}};
  for (const std::string& id : object_ids)
    for (std::size_t k = 0; k < 7; ++k) c.push_back(PoseColumn(id + "_" + kPoseSuffixes[k], k));
  return c;
}

bool UsableAsFileName(const std::string& id) {
  return !id.empty() && id != "." && id != ".." && id.find_first_of("/\\\n\r\t,\"") == std::string::npos;
}

}  // namespace intentscope::study::detail

namespace intentscope::study {

std::filesystem::path FileInsideStudy(const std::filesystem::path& studyDir, const std::filesystem::path& relative) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root = fs::canonical(studyDir, ec);
  const fs::path path = studyDir / relative;
  if (ec) return path;  // no study folder: opening the file says so
  if (!detail::InsideFolder(root, relative))
    throw InputError(path.string(), 0, 0, "",
                     fmt::format("lies outside the study folder {} (following symlinks); a study may only use "
                                 "files inside its folder",
                                 root.string()));
  return path;
}

}  // namespace intentscope::study
