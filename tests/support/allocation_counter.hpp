// Counts every heap allocation of the process (malloc, calloc, realloc, aligned allocations and
// every operator new), not only Eigen's, while a counter is active. Linked into the tests and
// benchmarks that need it (target ictl_allocation_counter); not part of the library.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace ictl_support {

/// Allocations since the process started counting (monotonic; compare two readings).
std::int64_t allocations();

/// Allocations made while this object lives. In a build with EIGEN_RUNTIME_NO_MALLOC (option
/// ICTL_EIGEN_NO_MALLOC), Eigen's own check is switched on for the scope as well, so an Eigen
/// allocation also fails an assertion where it happens.
class AllocationScope {
 public:
  AllocationScope() : start_(allocations()) {
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(false);
#endif
  }
  ~AllocationScope() {
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(true);
#endif
  }
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
  std::int64_t count() const { return allocations() - start_; }

 private:
  std::int64_t start_;
};

}  // namespace ictl_support
