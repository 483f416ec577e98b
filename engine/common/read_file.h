#pragma once

// Reading an input file whole, safely: only regular files (a directory, a
// FIFO or a device such as /dev/zero is refused before anything is read, and
// opening never blocks), and only up to a size limit, so that a wrong path
// cannot hang the program or fill its memory (docs/FORMAT.md, "Limits").

#include <cstdint>
#include <filesystem>
#include <string>

namespace intentscope {

/// Per-file size limits of the files Intentscope reads.
inline constexpr std::uintmax_t kMaxTableFileBytes = std::uintmax_t{256} << 20;  ///< CSV: streams, labels (256 MiB)
inline constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t{64}
                                                    << 20;  ///< JSON: manifests, scenes, models (64 MiB)
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{64} << 20;  ///< other text (ELAN .eaf)

/// Replaces `out` with the contents of `path` (`out` is reused, so a caller
/// reading many files keeps one buffer). Throws intentscope::InputError
/// naming the file for: a file that cannot be opened (with the OS reason),
/// anything but a regular file (after following symlinks), a file larger
/// than `max_bytes`, and read errors.
void ReadRegularFile(const std::filesystem::path& path, std::string& out, std::uintmax_t max_bytes);

}  // namespace intentscope
