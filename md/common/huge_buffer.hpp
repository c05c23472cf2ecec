#pragma once
// Memory for large per-particle and per-cell arrays: aligned to 2 MiB and advised as huge-page
// backed (madvise MADV_HUGEPAGE, effective when transparent huge pages are in "madvise" or
// "always" mode). Trivially destructible element types only.

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

namespace haff::md {

struct FreeDeleter {
  void operator()(void* p) const { std::free(p); }
};
template <class T>
using HugeBuffer = std::unique_ptr<T, FreeDeleter>;

template <class T>
HugeBuffer<T> allocate_huge(std::size_t n) {
  static_assert(std::is_trivially_destructible_v<T>);
  constexpr std::size_t align = std::size_t{2} << 20;
  std::size_t bytes = n * sizeof(T);
  if (bytes == 0) bytes = sizeof(T);
  bytes = (bytes + align - 1) / align * align;
  void* p = std::aligned_alloc(align, bytes);
  if (p == nullptr) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);
  return HugeBuffer<T>(static_cast<T*>(p));
}

// std::allocator replacement for large vectors: 2 MiB-aligned, huge-page-advised blocks for
// allocations of at least 1 MiB, ordinary new below that.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}  // NOLINT(google-explicit-constructor)
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < (std::size_t{1} << 20)) return static_cast<T*>(::operator new(bytes));
    constexpr std::size_t align = std::size_t{2} << 20;
    const std::size_t rounded = (bytes + align - 1) / align * align;
    void* p = std::aligned_alloc(align, rounded);
    if (p == nullptr) throw std::bad_alloc();
    madvise(p, rounded, MADV_HUGEPAGE);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < (std::size_t{1} << 20)) {
      ::operator delete(p);
    } else {
      std::free(p);
    }
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};
template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace haff::md
