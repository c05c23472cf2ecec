#include "app/commands/share_dir.hpp"

#include <system_error>

namespace haff::app {

std::filesystem::path share_dir() {
  std::error_code error;
  auto exe = std::filesystem::canonical("/proc/self/exe", error);
  if (error) return std::filesystem::path("share") / "haff";  // no /proc: relative to the working directory
  return (exe.parent_path().parent_path() / "share" / "haff").lexically_normal();
}

std::string share_path(const std::string& relative) {
  return (share_dir() / relative).string();
}

}  // namespace haff::app
