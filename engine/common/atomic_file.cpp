#include "engine/common/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "engine/common/parallel_for.h"

namespace intentscope {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const fs::path& path, const char* what, int err) {
  throw std::runtime_error(fmt::format("cannot write '{}': {} failed: {}", path.string(), what, std::strerror(err)));
}

fs::path ParentOf(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// Makes the folder's entries (a rename into it) durable. A folder we may
// write into but not open (no read permission), or a file system that cannot
// fsync folders (EINVAL), is left to the kernel: nothing more can be done.
void SyncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    Fail(dir, "fsync of the folder", err);
  }
  ::close(fd);
}

void WriteAll(int fd, const fs::path& path, std::string_view contents, bool sync) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail(path, "write", errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (sync && ::fsync(fd) != 0) Fail(path, "fsync", errno);
}

// Workers for unlinking the files of a replaced folder, which waits on the
// disk (≈ 3 ms a file on an ext4 mounted with online discard).
constexpr unsigned kDiskWorkers = 8;

// `root` and every folder below it (symlinks not followed).
std::vector<fs::path> FoldersOf(const fs::path& root) {
  std::vector<fs::path> folders{root};
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root))
    if (e.is_directory() && !e.is_symlink()) folders.push_back(e.path());
  return folders;
}

// Removes a folder tree, best effort (never throws): the files of its
// folders in parallel, then the emptied folders.
void RemoveTree(const fs::path& root) noexcept {
  try {
    const std::vector<fs::path> folders = FoldersOf(root);
    ParallelFor(folders.size(), kDiskWorkers, [&](std::size_t i, unsigned) {
      for (const fs::directory_entry& e : fs::directory_iterator(folders[i]))
        if (e.is_symlink() || !e.is_directory()) fs::remove(e.path());
    });
  } catch (const std::exception&) {  // what is left, remove_all takes
  }
  std::error_code ignore;
  fs::remove_all(root, ignore);
}

// "<stem>.tmp-XXXXXX", X from mkstemp's alphabet; any stem when `stem` is empty.
bool IsTemporaryName(std::string_view name, std::string_view stem) {
  constexpr std::string_view kTag = ".tmp-";
  constexpr std::size_t kRandom = 6;
  if (name.size() < kTag.size() + kRandom + 1) return false;
  const std::size_t tag = name.size() - kRandom - kTag.size();
  if (name.substr(tag, kTag.size()) != kTag) return false;
  if (!stem.empty() && name.substr(0, tag) != stem) return false;
  for (const char c : name.substr(name.size() - kRandom))
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) return false;
  return true;
}

// Removes the temporaries of killed writers from `folder` (best effort: a
// failure here must not fail the write that triggered it): regular files,
// or with `directories` folders, named as IsTemporaryName says, last
// modified more than kStaleTemporarySeconds ago, and not flock-ed by a live
// writer (the lock is taken while the entry is removed).
void RemoveStaleTemporaries(const fs::path& folder, std::string_view stem, bool directories) {
  DIR* d = ::opendir(folder.c_str());
  if (d == nullptr) return;
  const std::time_t now = std::time(nullptr);
  while (const dirent* e = ::readdir(d)) {
    if (!IsTemporaryName(e->d_name, stem)) continue;
    const fs::path entry = folder / e->d_name;
    struct stat st {};
    if (::lstat(entry.c_str(), &st) != 0) continue;
    if (!(directories ? S_ISDIR(st.st_mode) : S_ISREG(st.st_mode))) continue;
    if (now - st.st_mtime <= kStaleTemporarySeconds) continue;
    const int fd = ::open(entry.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      std::error_code ignore;
      if (directories)
        RemoveTree(entry);
      else
        fs::remove(entry, ignore);
    }
    ::close(fd);
  }
  ::closedir(d);
}

}  // namespace

void WriteFileAtomically(const fs::path& path, std::string_view contents) {
  const fs::path folder = ParentOf(path);
  RemoveStaleTemporaries(folder, "", /*directories=*/false);
  // mkstemp picks a name no other writer (thread or process) is using.
  std::string tmp = path.string() + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) Fail(path, "mkstemp", errno);
  ::flock(fd, LOCK_EX);  // held until the rename: marks the temporary as in use
  ::fchmod(fd, 0644);
  try {
    WriteAll(fd, path, contents, /*sync=*/true);
    if (::rename(tmp.c_str(), path.c_str()) != 0) Fail(path, "rename", errno);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) Fail(path, "close", errno);
  SyncDirectory(folder);
}

void WriteNewFile(const fs::path& path, std::string_view contents) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) Fail(path, "open", errno);
  try {
    WriteAll(fd, path, contents, /*sync=*/false);  // DirectoryReplacement::Commit flushes them all at once
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) Fail(path, "close", errno);
}

DirectoryReplacement::DirectoryReplacement(const fs::path& dir) : target_(fs::weakly_canonical(fs::absolute(dir))) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "dir/" names dir
  const fs::path parent = target_.parent_path();
  fs::create_directories(parent);
  RemoveStaleTemporaries(parent, target_.filename().string(), /*directories=*/true);
  std::string tmp = target_.string() + ".tmp-XXXXXX";
  if (::mkdtemp(tmp.data()) == nullptr) Fail(target_, "mkdtemp", errno);
  staging_ = tmp;
  lock_fd_ = ::open(staging_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ >= 0) ::flock(lock_fd_, LOCK_EX);
  std::error_code ec;
  const fs::file_status old = fs::status(target_, ec);
  fs::permissions(staging_, fs::is_directory(old) ? old.permissions() : fs::perms(0755), ec);
}

DirectoryReplacement::~DirectoryReplacement() {
  if (!committed_) RemoveTree(staging_);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void DirectoryReplacement::Commit() {
  // One flush of the file system for every file and folder of the staging
  // tree: a thousand fsyncs would each wait for a journal commit of their
  // own (an import of 1,150 files took 1.2-1.5 s instead of 0.8-1.0 s).
  // syncfs reports a failed write-back of any of them (Linux ≥ 5.8).
  const int fd = lock_fd_ >= 0 ? lock_fd_ : ::open(staging_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) Fail(staging_, "open", errno);
  const int synced = ::syncfs(fd);
  const int sync_error = errno;
  if (fd != lock_fd_) ::close(fd);
  if (synced != 0) Fail(staging_, "syncfs", sync_error);
  const fs::path parent = target_.parent_path();
  fs::path old;  // where the old version ends up, if there was one
  if (!fs::exists(fs::symlink_status(target_))) {
    if (::rename(staging_.c_str(), target_.c_str()) != 0) Fail(target_, "rename", errno);
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    old = staging_;
  } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
    std::string aside = target_.string() + ".old-XXXXXX";
    if (::mkdtemp(aside.data()) == nullptr) Fail(target_, "mkdtemp", errno);
    if (::rename(target_.c_str(), aside.c_str()) != 0) Fail(target_, "rename aside", errno);
    if (::rename(staging_.c_str(), target_.c_str()) != 0) Fail(target_, "rename", errno);
    old = aside;
  } else {
    Fail(target_, "renameat2 (exchange)", errno);
  }
  committed_ = true;
  SyncDirectory(parent);
  if (!old.empty()) RemoveTree(old);
}

}  // namespace intentscope
