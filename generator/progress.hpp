// progress.hpp — a line on stderr now and then while a long generation runs.
//
// Most descriptions generate in well under a second; a large one (or a hostile one that slipped
// past the loader's bounds) can take minutes, and a silent process looks hung. A watcher thread
// waits until the generation has run `first` (3 s), then writes
//   mechgen: NAME: still deriving (STEP, 12 s)
// every `every` (10 s) until the generation ends. STEP is the pipeline step running (see
// generate.hpp). The lines go to stderr only: the outputs never depend on them.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace mechgen {

class Progress {
 public:
  struct Options {
    std::chrono::milliseconds first{3000};   // silence before the first line
    std::chrono::milliseconds every{10000};  // between lines
    // Where a line goes (without its newline); default: std::cerr.
    std::function<void(const std::string&)> write;
  };

  // Starts the watcher; `name` is the mechanism's.
  Progress(std::string name, Options options);
  explicit Progress(std::string name) : Progress(std::move(name), Options{}) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // Stops the watcher at once (it is waiting on a condition variable, not sleeping).
  ~Progress();

  // The step now running, named in the next lines.
  void step(const std::string& name);

  // The line written after `elapsed` in `step`.
  static std::string line(const std::string& mechanism, const std::string& step,
                          std::chrono::steady_clock::duration elapsed);

 private:
  void watch();

  std::string name_;
  Options options_;
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string step_ = "starting";
  bool done_ = false;
  std::thread watcher_;  // last: started once everything above is set
};

}  // namespace mechgen
