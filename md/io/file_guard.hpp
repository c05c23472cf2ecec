#pragma once
// Start-up checks of the files a run will write, so that a path that cannot be written fails
// before any work is done, and an exclusive lock so that two runs never write the same output or
// checkpoint.
//
//  - check_file_path: the path names a file (not empty, no trailing '/', not a directory); its
//    directory is created if missing, and a probe file is created and removed there, which proves
//    that the final rename will be allowed.
//  - FileLock: flock() on "<dir>/.<name>.lock", taken without waiting; a second process asking for
//    the same path is refused at once with the holder's process id. The lock file is removed when
//    the lock is released (the holder checks, after locking, that the file it locked is still the
//    one at that path, so removing it cannot let two processes hold the lock at once).
//  - remove_stray_partials: the ".<name>.partial-*" temporaries that a killed process left next to
//    a path (md/io/atomic_file.hpp); only call it while holding the path's lock.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace haff::md::io {

// Throws io::Error naming `key` and `path` when the path cannot be a file written by this process:
// it is empty or names a directory, something other than a regular file is there (a FIFO, a
// device, a socket, a symbolic link to nothing or to one of these), its name is too long for the
// file system once haff's temporary suffix is added, or no file can be created and written in its
// directory.
void check_file_path(const std::filesystem::path& path, std::string_view key);

// Throws io::Error "<what> = "<path>": the file name is N bytes; ..." when the name, once haff's
// temporary suffix is added, is longer than the file system of its directory takes.
void check_name_length(const std::filesystem::path& path, std::string_view what);

// What is at `path` when it is neither a regular file (or a symbolic link to one) nor absent: "a
// FIFO (named pipe)", "a character device", "a directory", "a symbolic link to X, which does not
// exist", ...; empty otherwise. Never opens the file (opening a FIFO would wait for a writer).
std::string not_a_regular_file(const std::filesystem::path& path);

// Throws io::Error "cannot read PATH: ..." unless `path` is an existing regular file (or a symbolic
// link to one), before anything opens it.
void require_regular_input(const std::filesystem::path& path);

// The most that haff adds to a file name for its temporaries: "." + name + ".partial-<pid>-<n>"
// (md/io/atomic_file.hpp) with a process id of up to 10 digits and n of up to 4; the lock and
// probe names are shorter.
inline constexpr std::size_t temporary_name_overhead = 1 + 9 + 10 + 1 + 4;

class FileLock {
 public:
  // Throws io::Error naming `key`, the path and the process holding it when it is locked.
  FileLock(const std::filesystem::path& guarded, std::string_view key);
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

  [[nodiscard]] const std::filesystem::path& lock_file() const { return lock_file_; }

 private:
  std::filesystem::path lock_file_;
  int fd_ = -1;
};

// The partial files removed.
std::vector<std::filesystem::path> remove_stray_partials(const std::filesystem::path& path);

}  // namespace haff::md::io
