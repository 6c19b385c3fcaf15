#include "hector/io/subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "hector/common/error.h"

extern char** environ;

namespace hector::io {
namespace {

// argv as posix_spawnp takes it (pointers into `args`, null-terminated)
std::vector<char*> ArgvOf(std::vector<std::string>* args) {
  std::vector<char*> argv;
  for (std::string& a : *args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return argv;
}

// waits for pid; the exit status, 128 + signal (*signal set), or -1 when waitpid fails
int WaitFor(pid_t pid, int* signal = nullptr) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (signal != nullptr) *signal = sig;
  return 128 + sig;
}

// RAII: SIGPIPE blocked for this thread while writing to a pipe whose reader may be gone; a
// SIGPIPE raised meanwhile is consumed before the old mask comes back.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_set_);
    sigaddset(&pipe_set_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_set_, &old_mask_);
  }
  ~SigpipeBlock() {
    if (!was_pending_) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_set_, nullptr, &zero) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

 private:
  sigset_t pipe_set_;
  sigset_t old_mask_;
  bool was_pending_ = false;
};

}  // namespace

ProcessResult RunProcess(const std::vector<std::string>& argv_in, const std::string& working_dir) {
  HECTOR_DEMAND(!argv_in.empty());
  ProcessResult result;
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    result.output = std::string("pipe: ") + std::strerror(errno);
    return result;
  }
  // child: stdout and stderr into the pipe, stdin from /dev/null, in working_dir
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (!working_dir.empty()) posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());
  std::vector<std::string> args = argv_in;
  std::vector<char*> argv = ArgvOf(&args);
  pid_t pid = -1;
  const int spawn_error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawn_error != 0) {
    close(pipe_fds[0]);
    result.output = std::strerror(spawn_error);
    return result;
  }
  // read until the child closes its end, then reap it
  char buffer[4096];
  for (;;) {
    const ssize_t got = read(pipe_fds[0], buffer, sizeof(buffer));
    if (got > 0) {
      result.output.append(buffer, static_cast<std::size_t>(got));
    } else if (got < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  close(pipe_fds[0]);
  result.exit_status = WaitFor(pid);
  return result;
}

ProcessPipe::ProcessPipe(const std::vector<std::string>& argv_in) {
  HECTOR_DEMAND(!argv_in.empty());
  program_ = argv_in.front();
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw ConfigError(program_ + ": pipe: " + std::strerror(errno));
  }
  // child: stdin from the pipe's read end (dup2 clears close-on-exec on the copy)
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  std::vector<std::string> args = argv_in;
  std::vector<char*> argv = ArgvOf(&args);
  pid_t pid = -1;
  const int spawn_error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[0]);
  if (spawn_error != 0) {
    close(pipe_fds[1]);
    throw ConfigError("cannot start '" + program_ + "': " + std::strerror(spawn_error));
  }
  fd_ = pipe_fds[1];
  pid_ = pid;
}

ProcessPipe::~ProcessPipe() { Close(); }

bool ProcessPipe::Write(const void* data, std::size_t size) {
  if (!ok_ || closed_) return false;
  SigpipeBlock block;
  const char* bytes = static_cast<const char*>(data);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = write(fd_, bytes + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      ok_ = false;
      error_ = program_ + " stopped reading its input: " +
               (n < 0 ? std::strerror(errno) : "short write");
      return false;
    }
  }
  return true;
}

bool ProcessPipe::Close() {
  if (closed_) return ok_;
  closed_ = true;
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  int signal = 0;
  const int status = WaitFor(pid_, &signal);
  if (status != 0) {
    ok_ = false;
    if (error_.empty()) {
      error_ = status < 0    ? "waitpid(" + program_ + "): " + std::strerror(errno)
               : signal != 0 ? program_ + " was killed by signal " + std::to_string(signal)
                             : program_ + " exited with status " + std::to_string(status);
    }
  }
  return ok_;
}

}  // namespace hector::io
