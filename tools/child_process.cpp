// child_process.cpp — see child_process.hpp.
#include "tools/child_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <pthread.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace mechgen::tools {

std::string find_on_path(std::string_view name) {
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "/usr/bin:/bin";
  while (true) {
    const auto colon = dirs.find(':');
    std::string dir(dirs.substr(0, colon));
    std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + std::string(name);
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) return "";
    dirs.remove_prefix(colon + 1);
  }
}

namespace {

// Writes all of `data` to `fd`; false when the reader went away (EPIPE) or on an error. SIGPIPE
// is blocked meanwhile (and a pending one consumed) so that a child that exits early does not
// kill this process.
bool write_all(int fd, std::string_view data) {
  sigset_t pipe_signal, previous;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &previous);
  bool ok = true;
  while (ok && !data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) data.remove_prefix(static_cast<std::size_t>(n));
  }
  const timespec no_wait{0, 0};
  while (sigtimedwait(&pipe_signal, nullptr, &no_wait) > 0) {
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return ok;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
}

// posix_spawn_file_actions_t, destroyed on every way out.
struct FileActions {
  posix_spawn_file_actions_t actions;
  FileActions() { posix_spawn_file_actions_init(&actions); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
};

// Starts `program` with `args` after argv[0]; throws naming the program when it cannot.
pid_t spawn(const std::string& program, const std::vector<std::string>& args, const FileActions& files) {
  if (program.empty()) throw std::runtime_error("program not found on PATH");
  std::vector<std::string> words{program};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  // The child starts with no signal blocked, whatever this process blocks meanwhile (a build that
  // holds SIGINT until its temporaries are gone must not make its compiler deaf to Ctrl-C).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &files.actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) throw std::runtime_error("cannot start " + program + ": " + std::strerror(spawned));
  return pid;
}

}  // namespace

int run_with_input(const std::string& program, std::string_view input, int output) {
  if (program.empty()) throw std::runtime_error("program not found on PATH");
  int to_child[2];
  if (::pipe2(to_child, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  pid_t pid = 0;
  {
    FileActions files;
    posix_spawn_file_actions_adddup2(&files.actions, to_child[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&files.actions, output, STDOUT_FILENO);
    try {
      pid = spawn(program, {}, files);
    } catch (...) {
      ::close(to_child[0]);
      ::close(to_child[1]);
      throw;
    }
  }
  ::close(to_child[0]);
  const bool written = write_all(to_child[1], input);
  ::close(to_child[1]);
  const int status = wait_for(pid);
  return written || status != 0 ? status : 1;
}

int run_program(const std::string& program, const std::vector<std::string>& args, int output) {
  FileActions files;
  posix_spawn_file_actions_addopen(&files.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&files.actions, output, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&files.actions, output, STDERR_FILENO);
  return wait_for(spawn(program, args, files));
}

}  // namespace mechgen::tools
