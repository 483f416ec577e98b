#pragma once

#include <filesystem>
#include <string_view>

namespace intentscope {

/// Replaces `path` with `contents` so that readers see either the old file or
/// the complete new one, never a torn write: the bytes go to a temporary file
/// in the same directory, are flushed to disk (fsync), and the temporary is
/// renamed over `path`. Parent directories must exist.
///
/// Throws std::runtime_error naming the path and the OS error on failure; the
/// previous file, if any, is left untouched and the temporary is removed.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace intentscope
