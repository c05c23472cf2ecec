#pragma once
// The signals that end a `haff run`, with an answer in every phase of the run:
//  - set-up (loading the configuration or the checkpoint, checking the files): nothing can be
//    saved yet; the run stops there and says so;
//  - the ensemble (building, equilibrating and running every realisation): the first signal stops
//    each running realisation at its next chunk of events and the checkpoint is written; a second
//    one ends the process at once;
//  - the final write (gathering the records, writing the output, or keeping the finished work in
//    the checkpoint): that write is what keeps the finished realisations, and it is short, so a
//    signal is deferred: haff says so at once, completes the write and then stops.
//
// Handled: SIGINT, SIGTERM (a batch scheduler at its time limit), SIGHUP (a closed terminal; left
// ignored when it was ignored at start, as under nohup) and SIGXCPU (a CPU-time limit, ulimit -t,
// whose hard limit follows with SIGKILL). Ignored for the lifetime of the run: SIGPIPE, so that a
// reader of the progress that went away (`haff run ... 2>&1 | head`) costs the progress lines, not
// the run. (SIGXFSZ is ignored by main(): a file size limit fails the write, reported like a full
// disk.)
//
// Test hook: raise_at() makes the process raise a signal itself at the start of a phase, so that a
// test can interrupt each phase deterministically (`haff run --raise-signal PHASE:SIGNAL`).

#include <atomic>
#include <csignal>
#include <optional>
#include <string>

namespace haff::app {

class RunSignals {
 public:
  RunSignals();
  ~RunSignals();
  RunSignals(const RunSignals&) = delete;
  RunSignals& operator=(const RunSignals&) = delete;

  // The ensemble starts: a first signal now asks for the checkpoint, a second ends the process.
  void ensemble();
  // From now on every signal is deferred (the final write).
  void finishing();

  // Raised by the first signal; read by the ensemble's supervising thread.
  [[nodiscard]] static const std::atomic<bool>& requested();
  // The first signal received, 0 when none.
  [[nodiscard]] static int received();
  // "SIGTERM"
  [[nodiscard]] static std::string name(int signal_number);
  // The exit status of a run stopped by the signal received: 128 + its number (130 if none).
  [[nodiscard]] static int exit_status();

  // Test hook: `spec` is "PHASE:SIGNAL" with PHASE one of setup, equilibration, production,
  // output and SIGNAL a name such as SIGTERM (or TERM). Throws std::invalid_argument on a bad spec.
  struct RaiseAt {
    std::string phase;
    int signal_number = 0;
  };
  static RaiseAt parse_raise_at(const std::string& spec);
};

// Raises the hook's signal once, when `phase` is the hook's phase.
class SignalHook {
 public:
  SignalHook() = default;
  explicit SignalHook(std::optional<RunSignals::RaiseAt> at) : at_(std::move(at)) {}
  void at(const std::string& phase);
  [[nodiscard]] bool wants(const std::string& phase) const { return at_ && at_->phase == phase; }

 private:
  std::optional<RunSignals::RaiseAt> at_;
  std::atomic<bool> raised_{false};
};

// For `haff merge` and `haff export`, whose output is one write: SIGINT, SIGTERM and SIGHUP remove
// the temporary of the output being written (md/io/atomic_file.hpp) and then end the process as
// they would have, so that no hidden partial file is left behind. SIGHUP ignored at start stays
// ignored.
void remove_temporaries_on_signal();

}  // namespace haff::app
