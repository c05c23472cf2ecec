#include "md/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "md/io/file_guard.hpp"
#include "md/io/h5.hpp"

namespace haff::md::io {

namespace {

// fsync of a file or directory, so that a rename is not persisted before the data it names.
void sync_path(const std::filesystem::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return;  // best effort: a directory that cannot be opened still gets the rename
  ::fsync(fd);
  ::close(fd);
}

// A visible name next to the destination for a result that could not take its place:
// "<stem>.kept-<pid><extension>", which no later run removes as a stray temporary.
std::filesystem::path kept_name(const std::filesystem::path& destination) {
  const auto dir = destination.parent_path();
  const std::string stem = destination.stem().string(), extension = destination.extension().string();
  for (unsigned n = 0;; ++n) {
    const auto name = dir / fmt::format("{}.kept-{}{}{}", stem, ::getpid(), n ? fmt::format("-{}", n) : "", extension);
    std::error_code ec;
    if (!std::filesystem::exists(name, ec)) return name;
  }
}

// The temporaries remove_open_temporaries() may unlink from a signal handler: fixed storage; a
// slot is claimed with one flag and its name published to the handler with another.
struct OpenTemporary {
  std::atomic<bool> claimed{false}, named{false};
  std::array<char, 4096> path{};
};
std::array<OpenTemporary, 16> open_temporaries;

int claim(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.size() >= open_temporaries[0].path.size()) return -1;
  for (std::size_t k = 0; k < open_temporaries.size(); ++k) {
    auto& slot = open_temporaries[k];
    if (slot.claimed.exchange(true)) continue;
    std::memcpy(slot.path.data(), text.c_str(), text.size() + 1);
    slot.named.store(true);
    return static_cast<int>(k);
  }
  return -1;  // more outputs open at once than slots: that one is not removed on a signal
}

void release(int k) {
  if (k < 0) return;
  auto& slot = open_temporaries[static_cast<std::size_t>(k)];
  slot.named.store(false);
  slot.claimed.store(false);
}

}  // namespace

void remove_open_temporaries() noexcept {
  for (auto& slot : open_temporaries)
    if (slot.named.load()) ::unlink(slot.path.data());
}

AtomicOutput::AtomicOutput(std::filesystem::path destination, IfExists policy)
    : destination_(std::move(destination)), policy_(policy) {
  if (destination_.filename().empty())
    throw Error(fmt::format("output path \"{}\" does not name a file", destination_.string()));
  // Whatever the policy: --force replaces a result file, never a device, a FIFO or a socket (nor
  // what a symbolic link points to).
  if (const std::string kind = not_a_regular_file(destination_); !kind.empty())
    throw Error(
        fmt::format("{} is {}: haff writes only regular files and does not replace anything else, even "
                    "with --force; choose another path",
                    destination_.string(), kind));
  check_name_length(destination_, "the output");
  if (policy_ == IfExists::refuse && std::filesystem::exists(destination_))
    throw Error(
        fmt::format("{} already exists; refusing to overwrite it (use --force to replace it)", destination_.string()));
  const auto dir = destination_.parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("cannot create the directory {}: {}", dir.string(), ec.message()));
  static std::atomic<unsigned> counter{0};
  temporary_ = dir / fmt::format(".{}.partial-{}-{}", destination_.filename().string(), ::getpid(), counter++);
  slot_ = claim(temporary_);
}

AtomicOutput::~AtomicOutput() {
  release(slot_);
  if (!committed_ && !keep_temporary_) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

std::filesystem::path AtomicOutput::keep_aside() {
  release(slot_);
  slot_ = -1;
  keep_temporary_ = true;
  const auto kept = kept_name(destination_);
  std::error_code ec;
  std::filesystem::rename(temporary_, kept, ec);
  if (ec) return temporary_;  // it stays under its temporary name, which the message then gives
  temporary_ = kept;
  return kept;
}

void AtomicOutput::commit() {
  if (committed_) return;
  if (!std::filesystem::exists(temporary_))
    throw Error(fmt::format("nothing was written to {} (for {})", temporary_.string(), destination_.string()));
  sync_path(temporary_, false);
  const auto dir = destination_.parent_path().empty() ? std::filesystem::path(".") : destination_.parent_path();
  if (const std::string kind = not_a_regular_file(destination_); !kind.empty()) {
    const auto kept = keep_aside();
    throw OutputKeptAside(fmt::format("{} became {} while this output was being written; not replacing it. The new "
                                      "output is kept as {}",
                                      destination_.string(), kind, kept.string()),
                          kept);
  }
  if (policy_ == IfExists::replace) {
    std::error_code ec;
    std::filesystem::rename(temporary_, destination_, ec);
    if (ec)
      throw Error(fmt::format("cannot rename {} to {}: {}", temporary_.string(), destination_.string(), ec.message()));
  } else {
    // link() fails if the destination exists: no window in which another file could be replaced.
    if (::link(temporary_.c_str(), destination_.c_str()) == 0) {
      ::unlink(temporary_.c_str());
    } else if (errno == EEXIST) {
      const auto kept = keep_aside();
      throw OutputKeptAside(fmt::format("{} appeared while this output was being written; not overwriting it. The "
                                        "new output is kept as {}",
                                        destination_.string(), kept.string()),
                            kept);
    } else {
      // Filesystems without hard links: check, then rename (a short race, reported if lost).
      if (std::filesystem::exists(destination_)) {
        const auto kept = keep_aside();
        throw OutputKeptAside(fmt::format("{} already exists; not overwriting it. The new output is kept as {}",
                                          destination_.string(), kept.string()),
                              kept);
      }
      std::error_code ec;
      std::filesystem::rename(temporary_, destination_, ec);
      if (ec)
        throw Error(
            fmt::format("cannot rename {} to {}: {}", temporary_.string(), destination_.string(), ec.message()));
    }
  }
  sync_path(dir, true);
  committed_ = true;
  release(slot_);
  slot_ = -1;
}

}  // namespace haff::md::io
