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

#include <filesystem>
#include <string_view>
#include <vector>

namespace haff::md::io {

// Throws io::Error naming `key` and `path` when the path cannot be a file written by this process.
void check_file_path(const std::filesystem::path& path, std::string_view key);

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
