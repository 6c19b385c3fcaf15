#include "hector/sweep/worker_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "hector/common/error.h"

extern char** environ;

namespace hector::sweep {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  std::size_t index = 0;
  pid_t pid = -1;
  Clock::time_point start;
};

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// starts one job in its own process group; returns -1 and sets *error when it cannot
pid_t Spawn(const WorkerJob& job, std::string* error) {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_init(&attr);
  const std::string log = job.log_path.empty() ? "/dev/null" : job.log_path;
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // own process group: a timeout kills the worker and anything it started
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    *error = job.argv[0] + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

WorkerOutcome FromWaitStatus(int status) {
  WorkerOutcome o;
  if (WIFEXITED(status)) {
    o.status = WorkerStatus::kExited;
    o.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    o.status = WorkerStatus::kSignaled;
    o.signal = WTERMSIG(status);
  }
  return o;
}

}  // namespace

void RunWorkerJobs(const std::vector<WorkerJob>& jobs, int parallel, double timeout_s,
                   const std::function<void(std::size_t, const WorkerOutcome&)>& on_done) {
  HECTOR_DEMAND(parallel >= 1);
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    // start workers up to the limit
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const std::size_t index = next++;
      HECTOR_DEMAND(!jobs[index].argv.empty());
      std::string error;
      const Clock::time_point start = Clock::now();
      const pid_t pid = Spawn(jobs[index], &error);
      if (pid < 0) {
        WorkerOutcome o;
        o.error = error;
        on_done(index, o);
        continue;
      }
      running.push_back({index, pid, start});
    }
    // reap the finished, kill the overdue
    bool reaped = false;
    for (std::size_t i = 0; i < running.size();) {
      Running& r = running[i];
      int status = 0;
      const pid_t done = waitpid(r.pid, &status, WNOHANG);
      const Clock::time_point now = Clock::now();
      WorkerOutcome o;
      bool finished = false;
      if (done == r.pid) {
        o = FromWaitStatus(status);
        finished = true;
      } else if (done < 0 && errno != EINTR) {
        o.status = WorkerStatus::kNotStarted;
        o.error = std::string("waitpid: ") + std::strerror(errno);
        finished = true;
      } else if (Seconds(r.start, now) > timeout_s) {
        kill(-r.pid, SIGKILL);
        kill(r.pid, SIGKILL);
        while (waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
        }
        o.status = WorkerStatus::kTimedOut;
        finished = true;
      }
      if (!finished) {
        ++i;
        continue;
      }
      o.wall_time_s = Seconds(r.start, Clock::now());
      const std::size_t index = r.index;
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
      on_done(index, o);
      reaped = true;
    }
    if (!reaped && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::string SelfExecutable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw ConfigError("cannot find the running executable (/proc/self/exe): " + ec.message());
  return self.string();
}

int ProcessorCount() {
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

}  // namespace hector::sweep
