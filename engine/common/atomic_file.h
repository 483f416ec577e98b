#pragma once

// Writing files and folders so that a reader — or the next run after a
// crash or kill — sees either the old version or the complete new one.

#include <filesystem>
#include <string_view>

namespace intentscope {

/// How old a leftover temporary (below) must be before the next write
/// removes it.
inline constexpr int kStaleTemporarySeconds = 60;

/// Replaces `path` with `contents` so that readers see either the old file or
/// the complete new one, never a torn write: the bytes go to a temporary file
/// `<path>.tmp-XXXXXX` in the same directory, are flushed to disk (fsync),
/// the temporary is renamed over `path` and the directory is fsynced (so the
/// rename itself survives a power loss). Parent directories must exist.
///
/// Leftovers: a writer killed before its rename leaves its temporary behind.
/// Every call first removes the `*.tmp-XXXXXX` regular files of the folder
/// that are older than kStaleTemporarySeconds and that no writer holds: each
/// writer holds an exclusive flock(2) on its temporary until the rename, so a
/// concurrent writer's file is never taken, however slow it is (the age rule
/// covers the instant between mkstemp and flock).
///
/// Throws std::runtime_error naming the path and the OS error on failure; the
/// previous file, if any, is left untouched and the temporary is removed.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// Creates `path` (which must not exist) and writes `contents`, without a
/// flush of its own: for files inside a DirectoryReplacement's staging
/// folder, which Commit() flushes as a whole before swapping it in. Throws
/// std::runtime_error naming the path.
void WriteNewFile(const std::filesystem::path& path, std::string_view contents);

/// Replaces a whole folder: the new version is written into a fresh sibling
/// staging folder `<dir>.tmp-XXXXXX`, and Commit() swaps it in with one
/// rename, so that at every instant `dir` is either the old folder or the
/// complete new one (a kill leaves at most the staging folder beside it,
/// which a later DirectoryReplacement of the same `dir` removes, by the rule
/// of WriteFileAtomically: older than kStaleTemporarySeconds and not locked).
///
/// Commit flushes the staging tree's files and folders to disk with one
/// syncfs(2) of their file system (it also waits for whatever else is being
/// written there: one journal commit instead of one per file), then
/// exchanges it with an existing `dir` (Linux renameat2 RENAME_EXCHANGE) or
/// renames it onto a missing one, fsyncs the parent and removes the old
/// version (its files unlinked eight folders at a time). Where the
/// file system cannot exchange, `dir` is first renamed aside to
/// `<dir>.old-XXXXXX`, so a kill at that instant leaves the old version
/// there, and the new one in the staging folder. A symlink `dir` is
/// resolved: the folder it points to is replaced.
///
/// Not committed (an exception, or no Commit call), the destructor removes
/// the staging folder. Throws std::runtime_error naming the folder.
class DirectoryReplacement {
 public:
  explicit DirectoryReplacement(const std::filesystem::path& dir);
  ~DirectoryReplacement();
  DirectoryReplacement(const DirectoryReplacement&) = delete;
  DirectoryReplacement& operator=(const DirectoryReplacement&) = delete;

  /// The folder to write the new version into (empty at first; mode 0755,
  /// or that of the folder it replaces).
  const std::filesystem::path& staging() const { return staging_; }
  /// The folder being replaced (symlinks resolved).
  const std::filesystem::path& target() const { return target_; }
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  int lock_fd_ = -1;  ///< flock on the staging folder while it is written
  bool committed_ = false;
};

}  // namespace intentscope
