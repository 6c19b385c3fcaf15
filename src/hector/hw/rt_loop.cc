#include "hector/hw/rt_loop.h"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "hector/common/error.h"

namespace hector::hw {
namespace {

constexpr std::int64_t kNsPerS = 1000000000;

std::int64_t NowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

// the value at quantile q of sorted values (nearest rank)
double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  return sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5)];
}

}  // namespace

LoopTimingStats ComputeLoopTiming(std::span<const double> wake_s,
                                  std::span<const double> deadline_s, double period_s,
                                  std::int64_t overruns, std::int64_t missed_deadlines) {
  HECTOR_DEMAND(wake_s.size() == deadline_s.size());
  LoopTimingStats stats;
  stats.ticks = static_cast<std::int64_t>(wake_s.size());
  stats.overruns = overruns;
  stats.missed_deadlines = missed_deadlines;
  std::vector<double> jitter, late;
  for (std::size_t i = 0; i < wake_s.size(); ++i) {
    late.push_back((wake_s[i] - deadline_s[i]) * 1e6);
    // the period between two wake-ups on consecutive deadlines (a skipped deadline is an
    // overrun, not jitter)
    if (i > 0 && std::abs(deadline_s[i] - deadline_s[i - 1] - period_s) < 0.5 * period_s) {
      jitter.push_back(std::abs(wake_s[i] - wake_s[i - 1] - period_s) * 1e6);
    }
  }
  std::sort(jitter.begin(), jitter.end());
  std::sort(late.begin(), late.end());
  stats.jitter_median_us = Quantile(jitter, 0.5);
  stats.jitter_p99_us = Quantile(jitter, 0.99);
  stats.jitter_max_us = jitter.empty() ? 0.0 : jitter.back();
  stats.lateness_median_us = Quantile(late, 0.5);
  stats.lateness_max_us = late.empty() ? 0.0 : late.back();
  return stats;
}

RealTimeLoop::RealTimeLoop(const RealTimeOptions& options, std::int64_t max_ticks)
    : options_(options) {
  HECTOR_DEMAND(options.period_s > 0.0 && max_ticks >= 0);
  period_ns_ = static_cast<std::int64_t>(std::llround(options.period_s * kNsPerS));
  wake_s_.reserve(static_cast<std::size_t>(max_ticks));
  deadline_s_.reserve(static_cast<std::size_t>(max_ticks));
}

std::vector<std::string> RealTimeLoop::Prepare() {
  std::vector<std::string> warnings;
  if (options_.lock_memory) {
    locked_ = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    if (!locked_) {
      warnings.push_back(std::string("mlockall refused (") + std::strerror(errno) +
                         "); going on with pageable memory");
    }
  }
  if (options_.sched_fifo) {
    sched_param param{};
    param.sched_priority = std::clamp(options_.fifo_priority, 1, 99);
    fifo_ = sched_setscheduler(0, SCHED_FIFO, &param) == 0;
    if (!fifo_) {
      warnings.push_back(std::string("SCHED_FIFO refused (") + std::strerror(errno) +
                         "); going on with the default scheduler");
    }
  }
  return warnings;
}

void RealTimeLoop::Start() { deadline_ns_ = NowNs() + period_ns_; }

double RealTimeLoop::WaitNextTick() {
  // the work of the last tick ended after this deadline: an overrun; skip what was missed
  std::int64_t now = NowNs();
  if (now > deadline_ns_) {
    ++overruns_;
    while (deadline_ns_ + period_ns_ <= now) {
      deadline_ns_ += period_ns_;
      ++missed_;
    }
  }
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns_ / kNsPerS);
  ts.tv_nsec = static_cast<long>(deadline_ns_ % kNsPerS);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
  now = NowNs();
  const double deadline_s = static_cast<double>(deadline_ns_) * 1e-9;
  if (wake_s_.size() < wake_s_.capacity()) {
    wake_s_.push_back(static_cast<double>(now) * 1e-9);
    deadline_s_.push_back(deadline_s);
  }
  deadline_ns_ += period_ns_;
  return deadline_s;
}

LoopTimingStats RealTimeLoop::Stats() const {
  LoopTimingStats stats =
      ComputeLoopTiming(wake_s_, deadline_s_, options_.period_s, overruns_, missed_);
  stats.sched_fifo = fifo_;
  stats.memory_locked = locked_;
  return stats;
}

}  // namespace hector::hw
