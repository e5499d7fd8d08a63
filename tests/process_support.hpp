// process_support.hpp — running the project's programs from the tests: a command through the
// shell, its exit code and what it printed on stdout and stderr.
#pragma once

#include "file_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace process_support {

struct RunResult {
  int exit_code;  // -1: it did not exit (killed by a signal)
  std::string out, err;
};

// One shell word, whatever the text.
inline std::string quoted(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// `program args...` with `env` (shell assignments, e.g. "PATH=/nowhere") set for it alone; with
// timeout_s > 0 it is killed after that many seconds (exit 124), so that a test of a bound on work
// fails instead of hanging when the bound breaks.
inline RunResult run(const std::string& program, const std::vector<std::string>& args, const std::string& env = "",
                     int timeout_s = 0) {
  static std::atomic<int> calls{0};
  const std::string base = (std::filesystem::temp_directory_path() /
                            ("mechgen_test_run." + std::to_string(::getpid()) + "." + std::to_string(calls++)))
                               .string();
  std::string command = env.empty() ? "" : env + " ";
  if (timeout_s > 0) command.append("timeout ").append(std::to_string(timeout_s)).append(" ");
  command.append(quoted(program));
  for (const auto& a : args) command.append(" ").append(quoted(a));  // append: GCC 12's -Wrestrict
  command.append(" >").append(base).append(".out 2>").append(base).append(".err");  // misfires on +
  const int status = std::system(command.c_str());
  RunResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, file_support::slurp(base + ".out"),
              file_support::slurp(base + ".err")};
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

}  // namespace process_support
