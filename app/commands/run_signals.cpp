#include "app/commands/run_signals.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "md/io/atomic_file.hpp"

namespace haff::app {

namespace {

// What the handler may touch: lock-free atomics and sig_atomic_t (async-signal-safe), and the
// messages below, made before any signal can arrive.
std::atomic<bool> requested_flag{false};
volatile std::sig_atomic_t first_signal = 0;
enum Mode : int { setting_up = 0, running_ensemble = 1, writing_output = 2 };
std::atomic<int> mode{setting_up};
std::atomic<bool> told{false};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

constexpr std::array<int, 4> handled{SIGINT, SIGTERM, SIGHUP, SIGXCPU};
std::array<struct sigaction, handled.size()> previous{};
std::array<bool, handled.size()> installed{};
struct sigaction previous_pipe {};

// One message per handled signal and mode, written with write(2) from the handler.
struct Message {
  std::array<char, 200> text{};
  std::size_t size = 0;
};
std::array<std::array<Message, 3>, handled.size()> messages{};

std::size_t index_of(int s) {
  for (std::size_t k = 0; k < handled.size(); ++k)
    if (handled[k] == s) return k;
  return 0;
}

void make_messages() {
  for (std::size_t k = 0; k < handled.size(); ++k) {
    const std::string n = RunSignals::name(handled[k]);
    const std::array<std::string, 3> text{
        "",
        fmt::format("haff run: {} received: stopping every running realisation at its next chunk of events and "
                    "writing the checkpoint (a second {} ends haff at once, losing the work since the last "
                    "checkpoint)\n",
                    n, n),
        fmt::format("haff run: {} received while the output is being written: haff stops once it is complete\n", n)};
    for (std::size_t m = 0; m < text.size(); ++m) {
      auto& out = messages[k][m];
      out.size = std::min(text[m].size(), out.text.size());
      std::memcpy(out.text.data(), text[m].data(), out.size);
    }
  }
}

void tell(int s, int m) {
  if (told.exchange(true)) return;
  const auto& message = messages[index_of(s)][static_cast<std::size_t>(m)];
  if (message.size > 0 && ::write(STDERR_FILENO, message.text.data(), message.size) < 0) {
    // Nothing to do: the signal is still acted on.
  }
}

extern "C" void on_signal(int s) {
  const int saved_errno = errno;
  const int m = mode.load();
  if (m == writing_output) {
    // The final write keeps the finished work: every signal waits for it.
    if (first_signal == 0) first_signal = s;
    requested_flag.store(true);
    tell(s, m);
  } else if (requested_flag.load()) {
    // Past a CPU-time limit the kernel repeats SIGXCPU every CPU second until the hard limit: that
    // is no second request from anyone.
    if (s == SIGXCPU) {
      errno = saved_errno;
      return;
    }
    std::signal(s, SIG_DFL);
    std::raise(s);
  } else {
    first_signal = s;
    requested_flag.store(true);
    tell(s, m);
  }
  errno = saved_errno;
}

}  // namespace

RunSignals::RunSignals() {
  make_messages();
  requested_flag.store(false);
  first_signal = 0;
  told.store(false);
  mode.store(setting_up);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  // Interrupted system calls restart: a signal must not fail a write in progress.
  action.sa_flags = SA_RESTART;
  for (std::size_t k = 0; k < handled.size(); ++k) {
    sigaction(handled[k], nullptr, &previous[k]);
    // nohup's choice is kept: a run started under it goes on when the terminal closes.
    if (handled[k] == SIGHUP && previous[k].sa_handler == SIG_IGN) continue;
    installed[k] = sigaction(handled[k], &action, nullptr) == 0;
  }
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &previous_pipe);
}

RunSignals::~RunSignals() {
  for (std::size_t k = 0; k < handled.size(); ++k)
    if (installed[k]) sigaction(handled[k], &previous[k], nullptr);
  sigaction(SIGPIPE, &previous_pipe, nullptr);
}

void RunSignals::ensemble() {
  mode.store(running_ensemble);
}

void RunSignals::finishing() {
  told.store(false);
  mode.store(writing_output);
}

const std::atomic<bool>& RunSignals::requested() {
  return requested_flag;
}

int RunSignals::received() {
  return static_cast<int>(first_signal);
}

std::string RunSignals::name(int s) {
  switch (s) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    case SIGXCPU:
      return "SIGXCPU";
    case SIGQUIT:
      return "SIGQUIT";
    case SIGUSR1:
      return "SIGUSR1";
    case SIGUSR2:
      return "SIGUSR2";
    default:
      return fmt::format("signal {}", s);
  }
}

int RunSignals::exit_status() {
  const int s = received();
  return 128 + (s != 0 ? s : SIGINT);
}

RunSignals::RaiseAt RunSignals::parse_raise_at(const std::string& spec) {
  const auto colon = spec.find(':');
  RaiseAt at;
  if (colon != std::string::npos) {
    at.phase = spec.substr(0, colon);
    std::string signal = spec.substr(colon + 1);
    if (signal.rfind("SIG", 0) != 0) signal = "SIG" + signal;
    for (int s : handled)
      if (name(s) == signal) at.signal_number = s;
  }
  const bool phase_known =
      at.phase == "setup" || at.phase == "equilibration" || at.phase == "production" || at.phase == "output";
  if (!phase_known || at.signal_number == 0)
    throw std::invalid_argument(fmt::format(
        "--raise-signal \"{}\": give PHASE:SIGNAL, PHASE one of setup, equilibration, production, output and "
        "SIGNAL one of SIGINT, SIGTERM, SIGHUP, SIGXCPU",
        spec));
  return at;
}

namespace {

extern "C" void remove_temporaries_and_end(int s) {
  md::io::remove_open_temporaries();
  std::signal(s, SIG_DFL);
  std::raise(s);
}

}  // namespace

void remove_temporaries_on_signal() {
  struct sigaction action {};
  action.sa_handler = remove_temporaries_and_end;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction before {};
    sigaction(s, nullptr, &before);
    if (s == SIGHUP && before.sa_handler == SIG_IGN) continue;
    sigaction(s, &action, nullptr);
  }
}

void SignalHook::at(const std::string& phase) {
  if (!wants(phase) || raised_.exchange(true)) return;
  std::raise(at_->signal_number);
}

}  // namespace haff::app
