// Interposes the C allocation functions of glibc and the C++ allocation operators. Each counts,
// then forwards to glibc's own implementation (__libc_*), so nothing else changes.
//
// Under AddressSanitizer (ICTL_COUNT_NEW_ONLY, set by ICTL_SANITIZE) the sanitizer owns malloc:
// only the C++ operators are replaced, forwarding to the (intercepted) malloc, and Eigen's own
// allocations are caught by EIGEN_RUNTIME_NO_MALLOC in that build instead.
#include "allocation_counter.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#ifndef ICTL_COUNT_NEW_ONLY
// glibc's own allocator entry points: reserved names by design, since this file replaces malloc.
extern "C" {
void* __libc_malloc(std::size_t);                 // NOLINT(bugprone-reserved-identifier)
void* __libc_calloc(std::size_t, std::size_t);    // NOLINT(bugprone-reserved-identifier)
void* __libc_realloc(void*, std::size_t);         // NOLINT(bugprone-reserved-identifier)
void* __libc_memalign(std::size_t, std::size_t);  // NOLINT(bugprone-reserved-identifier)
void __libc_free(void*);                          // NOLINT(bugprone-reserved-identifier)
}
#endif

namespace {
std::atomic<std::int64_t> g_allocations{0};
inline void count() { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

std::int64_t ictl_support::allocations() { return g_allocations.load(std::memory_order_relaxed); }

#ifdef ICTL_COUNT_NEW_ONLY
namespace {
void* raw_malloc(std::size_t n) { return std::malloc(n); }  // NOLINT(cppcoreguidelines-no-malloc)
void* raw_memalign(std::size_t a, std::size_t n) {
  void* p = nullptr;
  return posix_memalign(&p, a, n) == 0 ? p : nullptr;
}
void raw_free(void* p) { std::free(p); }  // NOLINT(cppcoreguidelines-no-malloc)
}  // namespace
#else
extern "C" {
void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  count();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  count();
  return __libc_memalign(a, n);
}
void* memalign(std::size_t a, std::size_t n) {
  count();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  count();
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) { __libc_free(p); }
}
namespace {
void* raw_malloc(std::size_t n) { return __libc_malloc(n); }
void* raw_memalign(std::size_t a, std::size_t n) { return __libc_memalign(a, n); }
void raw_free(void* p) { __libc_free(p); }
}  // namespace
#endif

namespace {
void* allocate(std::size_t n, std::size_t align = 0) {
  count();
  void* p =
      align > alignof(std::max_align_t) ? raw_memalign(align, n ? n : 1) : raw_malloc(n ? n : 1);
  if (p == nullptr) {
    throw std::bad_alloc();
  }
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  return allocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return allocate(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  count();
  return raw_malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  count();
  return raw_malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { raw_free(p); }
void operator delete[](void* p) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t) noexcept { raw_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
