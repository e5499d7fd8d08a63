// progress.cpp — see progress.hpp.
#include "progress.hpp"

#include <iostream>

namespace mechgen {

Progress::Progress(std::string name, Options options)
    : name_(std::move(name)),
      options_(std::move(options)),
      started_(std::chrono::steady_clock::now()),
      watcher_([this] { watch(); }) {}

Progress::~Progress() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  watcher_.join();
}

void Progress::step(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  step_ = name;
}

std::string Progress::line(const std::string& mechanism, const std::string& step,
                           std::chrono::steady_clock::duration elapsed) {
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(elapsed).count();
  return "mechgen: " + mechanism + ": still deriving (" + step + ", " + std::to_string(seconds) + " s)";
}

void Progress::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  auto next = started_ + options_.first;
  while (!wake_.wait_until(lock, next, [this] { return done_; })) {
    const std::string text = line(name_, step_, std::chrono::steady_clock::now() - started_);
    lock.unlock();  // a slow stderr never holds up step()
    if (options_.write)
      options_.write(text);
    else
      std::cerr << text + "\n" << std::flush;  // one write: the line is not interleaved
    lock.lock();
    next += options_.every;
  }
}

}  // namespace mechgen
