// Child processes of the tools around a run (gnuplot for the figures, ffmpeg for video and
// snapshots): the one place that spawns them (posix_spawnp, looked up on PATH, the parent's
// environment). Not for the 1 kHz path: starting a process allocates and blocks.
//
// Usage:
//   // run to completion, output captured (gnuplot)
//   const io::ProcessResult r = io::RunProcess({"gnuplot", "plots.gp"}, run_dir);
//   if (!r.started()) ...;  // r.output says why (e.g. "No such file or directory")
//   if (r.exit_status != 0) ...;  // r.output holds what it printed
//
//   // feed its stdin (ffmpeg reading raw frames)
//   io::ProcessPipe ffmpeg({"ffmpeg", "-f", "rawvideo", ..., "-i", "-", "out.mp4"});
//   ffmpeg.Write(frame.data(), frame.size());
//   if (!ffmpeg.Close()) ...;  // ffmpeg.error() says why
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace hector::io {

/// What a process run to completion did.
struct ProcessResult {
  /// Exit code; 128 + the signal number when a signal ended it; -1 when it could not be
  /// started (or waited for).
  int exit_status = -1;
  /// Everything it wrote to stdout and stderr, interleaved; the reason when it did not start.
  std::string output;
  /// True when the program was started (it may still have failed).
  bool started() const { return exit_status >= 0; }
};

/// Runs argv[0] (looked up on PATH) with the arguments argv[1..] in `working_dir` (empty: the
/// current directory), stdin from /dev/null, stdout and stderr captured, and waits for it.
/// Never throws for a program that is missing or fails: the result says so.
ProcessResult RunProcess(const std::vector<std::string>& argv,
                         const std::string& working_dir = "");

/// A child process that reads what the parent writes to its stdin (its stdout and stderr are
/// the parent's). Not copyable; the destructor closes the pipe and waits for the child.
class ProcessPipe {
 public:
  /// Starts argv[0] (looked up on PATH) with argv[1..]. Throws ConfigError naming the program
  /// when it cannot be started.
  explicit ProcessPipe(const std::vector<std::string>& argv);
  ~ProcessPipe();
  ProcessPipe(const ProcessPipe&) = delete;
  ProcessPipe& operator=(const ProcessPipe&) = delete;

  /// Writes `size` bytes to the child's stdin. Returns false (the reason in error()) when the
  /// child has stopped reading; SIGPIPE is blocked during the write, never raised. After a
  /// failed write or Close() every write returns false.
  bool Write(const void* data, std::size_t size);
  /// Closes the child's stdin and waits for it. True when it exited with status 0 and every
  /// write succeeded. Idempotent.
  bool Close();
  /// Why a write or the child failed (empty while all is well).
  const std::string& error() const { return error_; }
  /// The program name (argv[0]).
  const std::string& program() const { return program_; }

 private:
  std::string program_;
  int fd_ = -1;
  pid_t pid_ = -1;
  bool ok_ = true;
  bool closed_ = false;
  std::string error_;
};

}  // namespace hector::io
