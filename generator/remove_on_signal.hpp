// remove_on_signal.hpp — temporaries that SIGINT, SIGTERM and SIGHUP do not leave behind.
//
// While at least one path is registered, a handler for the three signals unlinks every
// registered path (unlink(2) only: async-signal-safe), puts back the disposition the process had
// before and raises the signal again, so that the process ends as the signal would have ended it.
// A signal the process ignored (nohup) stays ignored. Single-threaded use: the registry is
// changed with the signals blocked, so the handler never sees it half-changed.
#pragma once

#include <csignal>
#include <string>

namespace mechgen {

// Blocks SIGINT, SIGTERM and SIGHUP for its lifetime: for a file to be created and registered
// (or renamed and unregistered) with no signal in between.
class BlockCleanupSignals {
 public:
  BlockCleanupSignals();
  ~BlockCleanupSignals();
  BlockCleanupSignals(const BlockCleanupSignals&) = delete;
  BlockCleanupSignals& operator=(const BlockCleanupSignals&) = delete;

 private:
  sigset_t previous_;
};

// `path` is unlinked by the signals while the object lives (the object only registers it: it
// removes nothing when destroyed).
class RemoveOnSignal {
 public:
  explicit RemoveOnSignal(std::string path);
  ~RemoveOnSignal();
  RemoveOnSignal(const RemoveOnSignal&) = delete;
  RemoveOnSignal& operator=(const RemoveOnSignal&) = delete;

 private:
  friend void remove_registered_paths() noexcept;
  const std::string path_;
  RemoveOnSignal* next_ = nullptr;  // the registry: a list the handler walks
};

}  // namespace mechgen
