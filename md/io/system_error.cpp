#include "md/io/system_error.hpp"

#include <sys/resource.h>

#include <cerrno>
#include <system_error>

#include <fmt/format.h>

namespace haff::md::io {

std::string file_size_limit_note() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return {};
  const auto bytes = static_cast<unsigned long long>(limit.rlim_cur);
  return fmt::format("; this process may write files of at most {} bytes (its file size limit, ulimit -f = {})", bytes,
                     bytes / 1024);
}

std::string system_error_text(int code) {
  std::string text = std::error_code(code, std::generic_category()).message();
  if (code == EFBIG) text += file_size_limit_note();
  return text;
}

}  // namespace haff::md::io
