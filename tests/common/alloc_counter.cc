#include "common/alloc_counter.h"

#include <atomic>
#include <cerrno>
#include <cstddef>

// glibc's real allocator entry points.
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* p);
}

namespace {
std::atomic<std::int64_t> g_count{0};
std::atomic<bool> g_on{false};
inline void Note() {
  if (g_on.load(std::memory_order_relaxed)) g_count.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

namespace hector::test {
std::int64_t AllocationCount() { return g_count.load(); }
bool SetAllocationCounting(bool on) { return g_on.exchange(on); }
}  // namespace hector::test

extern "C" {

void* malloc(size_t size) {
  Note();
  return __libc_malloc(size);
}

void* calloc(size_t n, size_t size) {
  Note();
  return __libc_calloc(n, size);
}

void* realloc(void* p, size_t size) {
  Note();
  return __libc_realloc(p, size);
}

void* memalign(size_t alignment, size_t size) {
  Note();
  return __libc_memalign(alignment, size);
}

void* aligned_alloc(size_t alignment, size_t size) {
  Note();
  return __libc_memalign(alignment, size);
}

int posix_memalign(void** out, size_t alignment, size_t size) {
  Note();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

void free(void* p) { __libc_free(p); }

}  // extern "C"
