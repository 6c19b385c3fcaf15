// Counts heap allocations in a test binary (STYLE.md section 5). Linking hector_test_support
// interposes malloc, calloc, realloc, aligned_alloc, posix_memalign and memalign (glibc), so
// Eigen's heap and operator new are both seen. Usage:
//
//   hector::test::AllocCounter counter;   // starts counting on this thread's calls
//   for (...) solver.Solve(...);
//   EXPECT_EQ(counter.count(), 0);
#pragma once

#include <cstdint>

namespace hector::test {

/// Number of allocation calls since the process started counting (all threads).
std::int64_t AllocationCount();
/// Turns counting on or off (process-wide). Returns the previous state.
bool SetAllocationCounting(bool on);

/// RAII scope: counts allocations made while alive.
class AllocCounter {
 public:
  AllocCounter() : start_(AllocationCount()), was_on_(SetAllocationCounting(true)) {}
  ~AllocCounter() { SetAllocationCounting(was_on_); }
  AllocCounter(const AllocCounter&) = delete;
  AllocCounter& operator=(const AllocCounter&) = delete;
  std::int64_t count() const { return AllocationCount() - start_; }

 private:
  std::int64_t start_;
  bool was_on_;
};

}  // namespace hector::test
