// Worker processes of a sweep (issue #18): each trial runs as its own process (our own binary,
// `hector run ...`, through posix_spawn), at most N at a time, each with a wall-time limit. A
// worker that hangs is killed (its whole process group) and reported as timed out; one that a
// signal ends is reported with the signal; the others go on. Not for the control path.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace hector::sweep {

/// One worker process to run.
struct WorkerJob {
  std::vector<std::string> argv;  // argv[0]: a path, or a program name looked up on PATH
  std::string log_path;           // the worker's stdout and stderr go here (empty: /dev/null)
};

/// How a worker ended.
enum class WorkerStatus { kExited, kSignaled, kTimedOut, kNotStarted };

/// What one worker did.
struct WorkerOutcome {
  WorkerStatus status = WorkerStatus::kNotStarted;
  int exit_code = -1;        // kExited: its exit status
  int signal = 0;            // kSignaled: the signal that ended it
  double wall_time_s = 0.0;  // s, from spawn to reaping
  std::string error;         // kNotStarted: why
};

/// Runs jobs with at most `parallel` (>= 1) workers at a time, in index order, killing
/// (SIGKILL to its process group) a worker that runs longer than timeout_s of wall time.
/// on_done(index, outcome) is called in this process as each worker ends, in completion order.
void RunWorkerJobs(const std::vector<WorkerJob>& jobs, int parallel, double timeout_s,
                   const std::function<void(std::size_t, const WorkerOutcome&)>& on_done);

/// The path of the running executable (/proc/self/exe), for workers of our own binary.
std::string SelfExecutable();

/// The number of processors online (the default of --jobs), at least 1.
int ProcessorCount();

}  // namespace hector::sweep
