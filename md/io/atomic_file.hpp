#pragma once
// Atomic creation of a result file: it is written under a hidden temporary name in the same
// directory and renamed to its final name only when complete, so an interrupted or failed run never
// leaves a partial file where a result is expected. An existing file is refused unless replacing
// was asked for (`--force`).

#include <filesystem>
#include <string>

#include "md/io/h5.hpp"

namespace haff::md::io {

// A complete result that could not take its place (the destination appeared meanwhile) and was
// kept under another name.
class OutputKeptAside : public Error {
 public:
  OutputKeptAside(const std::string& message, std::filesystem::path kept_as)
      : Error(message), kept(std::move(kept_as)) {}
  std::filesystem::path kept;
};

// Removes the temporary file of every AtomicOutput of this process that is still open: for a
// program ended by a signal in the middle of a write (haff merge, haff export), whose temporaries
// nothing else would remove (haff run removes its own strays under its lock when it next starts).
// Async-signal-safe: it only unlinks names stored when each output was created.
void remove_open_temporaries() noexcept;

class AtomicOutput {
 public:
  // keep_aside: like refuse, but an existing file is only found at commit(), which then keeps the
  // new result under its kept name (for a run that checked the path when it started).
  enum class IfExists { refuse, replace, keep_aside };

  // Throws io::Error naming the path if it exists and policy is refuse. Creates the directory.
  AtomicOutput(std::filesystem::path destination, IfExists policy);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  // Removes the temporary file unless commit() succeeded (or kept it on purpose).
  ~AtomicOutput();

  [[nodiscard]] const std::filesystem::path& destination() const { return destination_; }
  // Where to write: ".<name>.partial-<pid>-<n>" next to the destination. Not created here.
  [[nodiscard]] const std::filesystem::path& temporary() const { return temporary_; }

  // Makes the (closed) temporary file durable and gives it its final name. With policy refuse,
  // a file that appeared at the destination meanwhile is not replaced: commit throws, and the
  // result is kept under "<stem>.kept-<pid><extension>" next to it (the message names it), a
  // name that later runs do not remove as a stray temporary.
  void commit();
  [[nodiscard]] bool committed() const { return committed_; }

 private:
  std::filesystem::path keep_aside();  // renames the temporary to the kept name and returns it

  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  int slot_ = -1;  // in the table of remove_open_temporaries()
  IfExists policy_;
  bool committed_ = false;
  bool keep_temporary_ = false;
};

}  // namespace haff::md::io
