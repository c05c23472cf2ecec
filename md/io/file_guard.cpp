#include "md/io/file_guard.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "md/io/h5.hpp"
#include "md/io/system_error.hpp"

namespace haff::md::io {

namespace {

std::filesystem::path directory_of(const std::filesystem::path& path) {
  return path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
}

std::string errno_text(int code) {
  return system_error_text(code);
}

// "a FIFO (named pipe)" for a stat mode that is not a regular file.
std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

// The longest file name the file system of `dir` (or of its nearest existing ancestor) takes: 255
// bytes on Linux file systems.
std::size_t longest_name(std::filesystem::path dir) {
  std::error_code ec;
  while (!std::filesystem::is_directory(dir, ec) && dir.has_parent_path() && dir.parent_path() != dir)
    dir = dir.parent_path();
  if (!std::filesystem::is_directory(dir, ec)) dir = ".";
  const long n = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  return n > 0 ? static_cast<std::size_t>(n) : 255;
}

}  // namespace

std::string not_a_regular_file(const std::filesystem::path& path) {
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) return {};  // nothing there (or not reachable: reported on use)
  if (S_ISREG(link.st_mode)) return {};
  if (!S_ISLNK(link.st_mode)) return kind_of(link.st_mode);
  std::error_code ec;
  const auto target = std::filesystem::read_symlink(path, ec);
  const std::string to = ec ? std::string("?") : target.string();
  struct stat followed {};
  if (::stat(path.c_str(), &followed) != 0) return fmt::format("a symbolic link to {}, which does not exist", to);
  if (S_ISREG(followed.st_mode)) return {};
  return fmt::format("a symbolic link to {}, which is {}", to, kind_of(followed.st_mode));
}

void require_regular_input(const std::filesystem::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    const int e = errno;
    const std::string kind = not_a_regular_file(path);
    throw Error(fmt::format("cannot read {}: {}", path.string(), kind.empty() ? errno_text(e) : "it is " + kind));
  }
  if (!S_ISREG(info.st_mode))
    throw Error(fmt::format("cannot read {}: it is {}, not a regular file", path.string(), not_a_regular_file(path)));
}

void check_name_length(const std::filesystem::path& path, std::string_view what) {
  const std::size_t name = path.filename().string().size(), limit = longest_name(directory_of(path));
  if (name + temporary_name_overhead > limit)
    throw Error(fmt::format(
        "{} = \"{}\": the file name is {} bytes; haff writes it first under a temporary name up to {} bytes "
        "longer, and this file system takes names of at most {} bytes: shorten the name to {} bytes or fewer",
        what, path.string(), name, temporary_name_overhead, limit,
        limit > temporary_name_overhead ? limit - temporary_name_overhead : 0));
}

void check_file_path(const std::filesystem::path& path, std::string_view key) {
  const std::string text = path.string();
  if (text.empty()) throw Error(fmt::format("{} is empty: give the name of a file", key));
  if (text.back() == '/' || path.filename().empty() || path.filename() == "." || path.filename() == "..")
    throw Error(
        fmt::format("{} = \"{}\" names a directory, not a file (drop the trailing '/' or add a file name)", key, text));
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(
        fmt::format("{} = \"{}\" is a directory, not a file: give a file name, e.g. {}/haff.h5", key, text, text));
  // A device or a FIFO would be replaced by a regular file (or, as an input, wait forever); a
  // symbolic link to nothing would only be found when the result is ready.
  if (const std::string kind = not_a_regular_file(path); !kind.empty())
    throw Error(fmt::format("{} = \"{}\" is {}: haff writes its results only to regular files; choose another path",
                            key, text, kind));
  const auto dir = directory_of(path);
  check_name_length(path, key);
  if (!std::filesystem::exists(dir, ec)) {
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw Error(
          fmt::format("{} = \"{}\": cannot create its directory {}: {}", key, text, dir.string(), ec.message()));
  } else if (!std::filesystem::is_directory(dir, ec)) {
    throw Error(fmt::format("{} = \"{}\": {} is not a directory", key, text, dir.string()));
  }
  // A probe with one byte in it: creating, writing and removing a file there is what the run will do.
  const auto probe = dir / fmt::format(".{}.probe-{}", path.filename().string(), ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int e = errno;
    throw Error(fmt::format("{} = \"{}\": cannot create a file in {}: {}", key, text, dir.string(), errno_text(e)));
  }
  const char byte = 0;
  int failure = ::write(fd, &byte, 1) == 1 ? 0 : errno;
  if (::close(fd) != 0 && failure == 0) failure = errno;
  ::unlink(probe.c_str());
  if (failure != 0)
    throw Error(
        fmt::format("{} = \"{}\": cannot write a file in {}: {}", key, text, dir.string(), errno_text(failure)));
}

FileLock::FileLock(const std::filesystem::path& guarded, std::string_view key) {
  lock_file_ = directory_of(guarded) / fmt::format(".{}.lock", guarded.filename().string());
  for (;;) {
    fd_ = ::open(lock_file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      const int e = errno;
      throw Error(fmt::format("{} = \"{}\": cannot create the lock file {}: {}", key, guarded.string(),
                              lock_file_.string(), errno_text(e)));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      char holder[32] = {};
      const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (e == EWOULDBLOCK) {
        const std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : std::string("?");
        throw Error(
            fmt::format("{} = \"{}\" is in use by another haff run (process {}, lock file {}); wait for it "
                        "to finish or choose another path",
                        key, guarded.string(), pid, lock_file_.string()));
      }
      throw Error(
          fmt::format("{} = \"{}\": cannot lock {}: {}", key, guarded.string(), lock_file_.string(), errno_text(e)));
    }
    // The holder before us may have removed the file between our open and our flock: then we
    // locked a file that no longer has this name, and try again.
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(lock_file_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(fd_);
    fd_ = -1;
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The process id is only shown to a second run; the lock holds without it.
  }
}

FileLock::~FileLock() {
  if (fd_ < 0) return;
  ::unlink(lock_file_.c_str());
  ::close(fd_);
}

std::vector<std::filesystem::path> remove_stray_partials(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> removed;
  const std::string prefix = fmt::format(".{}.partial-", path.filename().string());
  std::error_code ec;
  for (std::filesystem::directory_iterator it(directory_of(path), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    std::error_code ignored;
    if (std::filesystem::remove(it->path(), ignored)) removed.push_back(it->path());
  }
  return removed;
}

}  // namespace haff::md::io
