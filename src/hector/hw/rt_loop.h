// The controller's real-time loop driver (issue 17 item 2, SPEC section 12): a fixed period on
// CLOCK_MONOTONIC with absolute sleeps (clock_nanosleep TIMER_ABSTIME, so the error of one
// tick does not carry into the next), optional SCHED_FIFO and mlockall when the process is
// permitted (a warning otherwise, and the loop goes on), and loop-timing statistics: period
// jitter |actual period - nominal| median / p99 / max, wake-up lateness and overruns (the
// tick's work ended after the next deadline; the missed deadlines are skipped, the grid kept).
// No heap in WaitNextTick(): the per-tick records are preallocated.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hector::hw {

/// Options of the loop.
struct RealTimeOptions {
  double period_s = 0.001;   // s, the control period
  bool sched_fifo = false;   // ask for SCHED_FIFO (needs CAP_SYS_NICE or an rtprio limit)
  int fifo_priority = 80;    // 1..99
  bool lock_memory = false;  // mlockall(MCL_CURRENT | MCL_FUTURE)
};

/// Loop-timing statistics over the recorded ticks.
struct LoopTimingStats {
  std::int64_t ticks = 0;          // wake-ups recorded
  std::int64_t overruns = 0;       // ticks whose work ended after the next deadline
  std::int64_t missed_deadlines = 0;  // deadlines skipped by those overruns
  double jitter_median_us = 0.0;   // |period - nominal| [us]
  double jitter_p99_us = 0.0;
  double jitter_max_us = 0.0;
  double lateness_median_us = 0.0; // wake-up time - deadline [us]
  double lateness_max_us = 0.0;
  bool sched_fifo = false;         // granted
  bool memory_locked = false;      // granted
};

/// Statistics of wake-up times [s] against their deadlines [s] (same length) for a nominal
/// period [s]; overruns and missed deadlines are the caller's counts. Allocates (setup/end
/// only).
LoopTimingStats ComputeLoopTiming(std::span<const double> wake_s,
                                  std::span<const double> deadline_s, double period_s,
                                  std::int64_t overruns, std::int64_t missed_deadlines);

/// The loop (see the file comment). Not copyable.
class RealTimeLoop {
 public:
  /// Records up to max_ticks wake-ups (allocated here).
  RealTimeLoop(const RealTimeOptions& options, std::int64_t max_ticks);
  RealTimeLoop(const RealTimeLoop&) = delete;
  RealTimeLoop& operator=(const RealTimeLoop&) = delete;

  /// SCHED_FIFO and mlockall as asked; returns a warning per refused request (empty when all
  /// were granted or none asked). Setup-time.
  std::vector<std::string> Prepare();
  /// The first deadline is one period from now.
  void Start();
  /// Sleeps until the next deadline (absolute); counts an overrun when it has passed already.
  /// Returns the deadline's time on CLOCK_MONOTONIC [s]. No allocation.
  double WaitNextTick();
  /// The statistics so far.
  LoopTimingStats Stats() const;

 private:
  RealTimeOptions options_;
  std::int64_t period_ns_ = 1000000;
  std::int64_t deadline_ns_ = 0;
  std::vector<double> wake_s_, deadline_s_;  // capacity max_ticks
  std::int64_t overruns_ = 0, missed_ = 0;
  bool fifo_ = false, locked_ = false;
};

}  // namespace hector::hw
