#pragma once
// The text of a failed system call, with what the process limits add to it: "File too large" is
// a file size limit (ulimit -f, RLIMIT_FSIZE) far more often than a file system's own limit, and
// says so with the limit's value.

#include <string>

namespace haff::md::io {

// strerror's text for `code` (an errno value), with the note below for EFBIG.
std::string system_error_text(int code);

// "; this process may write files of at most 1 MB (its file size limit, ulimit -f)", or empty
// when the limit is unlimited.
std::string file_size_limit_note();

}  // namespace haff::md::io
