// SPDX-License-Identifier: MIT
// sweepcircle: reserve a big std::vector and ask Linux for transparent huge pages before the
// first write.
//
// Why: a first-touch fault of a 4 KiB page costs microseconds, so the few hundred megabytes a
// million-point triangulation writes would fault tens of thousands of times; with THP in
// `madvise` mode, advising the page-aligned interior of the fresh buffer lets the kernel back it
// with 2 MiB pages (a few hundred faults). Only a hint: elsewhere it does nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sweepcircle {
namespace detail {

template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t{1} << 21;
  const std::size_t bytes = v.capacity() * sizeof(T);
  if (bytes < 4 * huge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(huge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

/// An allocator for the sweep's internal arrays. On Linux, blocks of 256 KiB or more are mapped
/// directly (so they go back to the system when freed, and leave no heap fragments), aligned to
/// 2 MiB and advised for huge pages, so no 4 KiB fault is taken at their head: a block under
/// 2 MiB becomes one huge page, a larger one is advised up to its last whole 2 MiB (its tail
/// stays in small pages, so no memory is wasted where the peak matters). Elsewhere: std::allocator.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  static constexpr std::size_t huge = std::size_t{1} << 21;
  static constexpr std::size_t threshold = std::size_t{1} << 18;

  T* allocate(std::size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n > (std::size_t{1} << 40) / sizeof(T)) throw std::bad_alloc();
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= threshold) {
      const std::size_t rounded = (bytes + huge - 1) & ~(huge - 1);
      void* raw = mmap(nullptr, rounded + huge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (raw == MAP_FAILED) throw std::bad_alloc();
      const auto begin = reinterpret_cast<std::uintptr_t>(raw);
      const std::uintptr_t aligned = (begin + huge - 1) & ~(huge - 1);
      if (aligned > begin) munmap(raw, aligned - begin);
      const std::uintptr_t end = begin + rounded + huge;
      if (end > aligned + rounded) munmap(reinterpret_cast<void*>(aligned + rounded), end - (aligned + rounded));
      void* p = reinterpret_cast<void*>(aligned);
      madvise(p, bytes < huge ? huge : bytes & ~(huge - 1), MADV_HUGEPAGE);
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= threshold) {
      munmap(p, (bytes + huge - 1) & ~(huge - 1));
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept { return false; }
};

template <class T>
using huge_vector = std::vector<T, HugePageAllocator<T>>;

}  // namespace detail
}  // namespace sweepcircle
