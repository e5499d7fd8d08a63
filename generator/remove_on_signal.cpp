#include "remove_on_signal.hpp"

#include <cerrno>
#include <unistd.h>

namespace mechgen {

void remove_registered_paths() noexcept;  // RemoveOnSignal's friend, called by the handler

namespace {

constexpr int cleanup_signals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int n_cleanup_signals = sizeof cleanup_signals / sizeof cleanup_signals[0];

// Changed only with the signals blocked; read by the handler.
RemoveOnSignal* registered = nullptr;
struct sigaction previous_actions[n_cleanup_signals];
bool handled[n_cleanup_signals];  // false: the process ignored the signal; left alone

sigset_t cleanup_set() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : cleanup_signals) sigaddset(&set, s);
  return set;
}

void on_signal(int signal) {
  const int saved_errno = errno;
  remove_registered_paths();
  for (int i = 0; i < n_cleanup_signals; ++i)
    if (cleanup_signals[i] == signal) sigaction(signal, &previous_actions[i], nullptr);
  // Blocked while this handler runs: delivered, with the previous disposition, when it returns.
  raise(signal);
  errno = saved_errno;
}

void install_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  action.sa_mask = cleanup_set();  // one cleanup at a time, even when two signals arrive
  for (int i = 0; i < n_cleanup_signals; ++i) {
    sigaction(cleanup_signals[i], nullptr, &previous_actions[i]);
    handled[i] = previous_actions[i].sa_handler != SIG_IGN;
    if (handled[i]) sigaction(cleanup_signals[i], &action, nullptr);
  }
}

void restore_handlers() {
  for (int i = 0; i < n_cleanup_signals; ++i)
    if (handled[i]) sigaction(cleanup_signals[i], &previous_actions[i], nullptr);
}

}  // namespace

void remove_registered_paths() noexcept {
  for (const RemoveOnSignal* r = registered; r; r = r->next_) unlink(r->path_.c_str());
}

BlockCleanupSignals::BlockCleanupSignals() {
  const sigset_t set = cleanup_set();
  sigprocmask(SIG_BLOCK, &set, &previous_);
}

BlockCleanupSignals::~BlockCleanupSignals() { sigprocmask(SIG_SETMASK, &previous_, nullptr); }

RemoveOnSignal::RemoveOnSignal(std::string path) : path_(std::move(path)) {
  BlockCleanupSignals blocked;
  if (!registered) install_handlers();
  next_ = registered;
  registered = this;
}

RemoveOnSignal::~RemoveOnSignal() {
  BlockCleanupSignals blocked;
  for (RemoveOnSignal** r = &registered; *r; r = &(*r)->next_)
    if (*r == this) {
      *r = next_;
      break;
    }
  if (!registered) restore_handlers();
}

}  // namespace mechgen
