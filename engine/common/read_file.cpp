#include "engine/common/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope {
namespace {

std::string Reason(int err) { return std::error_code(err, std::generic_category()).message(); }

std::string DescribeKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() { ::close(fd); }
};

}  // namespace

void ReadRegularFile(const std::filesystem::path& path, std::string& out, std::uintmax_t max_bytes) {
  const std::string file = path.string();
  // O_NONBLOCK: opening a FIFO without a writer must not wait for one.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(file, 0, 0, "", fmt::format("cannot open file: {}", Reason(errno)));
  const Descriptor guard{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(file, 0, 0, "", fmt::format("cannot open file: {}", Reason(errno)));
  if (!S_ISREG(st.st_mode))
    throw InputError(file, 0, 0, "", fmt::format("{} (expected a regular file)", DescribeKind(st.st_mode)));
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes)
    throw InputError(file, 0, 0, "",
                     fmt::format("file of {} bytes is larger than the limit of {} MiB for this kind of file "
                                 "(docs/FORMAT.md, \"Limits\")",
                                 size, max_bytes >> 20));
  out.resize(static_cast<std::size_t>(size));
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(file, 0, 0, "", fmt::format("read error: {}", Reason(errno)));
    if (n == 0) break;  // shrank meanwhile: what is there
    done += static_cast<std::size_t>(n);
  }
  out.resize(done);
}

}  // namespace intentscope
