// SPDX-License-Identifier: MIT
// sweepcircle: reserve a big std::vector and ask Linux for transparent huge pages before the
// first write.
//
// Why: a first-touch fault of a 4 KiB page costs microseconds, so the few hundred megabytes a
// million-point triangulation writes would fault tens of thousands of times; with THP in
// `madvise` mode, advising the page-aligned interior of the fresh buffer lets the kernel back it
// with 2 MiB pages (a few hundred faults). Only a hint: elsewhere it does nothing. Under a
// hypervisor a fault costs more (8.6 us per 4 KiB page on the project's machine: 2.1 ms per MiB
// written fresh, 0.07-0.18 in huge pages), so what huge pages cannot cover -- the unaligned head
// and tail of a std::vector's block -- is mapped in one call (MADV_POPULATE_WRITE, Linux 5.14)
// when the caller is about to write it (reserve_huge_to_write): 0.2-1.1 ms per MiB mapped and
// written. The measure that counts: 1M points on a plate with 10,000 holes, 0.75 -> 0.65 s.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace sweepcircle {
namespace detail {

/// Maps the whole pages inside [p, p + bytes) now, writable, in one system call instead of a
/// fault per page. Only for memory about to be written (it becomes resident); a hint: nothing
/// on kernels before 5.14 or outside Linux.
inline void populate_pages(void* p, std::size_t bytes) noexcept {
#if defined(__linux__)
#ifndef MADV_POPULATE_WRITE
  constexpr int MADV_POPULATE_WRITE = 23;  // <linux/mman.h>, Linux 5.14; older headers lack it
#endif
  static const std::uintptr_t page = [] {
    const long size = sysconf(_SC_PAGESIZE);
    return size > 0 ? static_cast<std::uintptr_t>(size) : std::uintptr_t{4096};
  }();
  const auto begin = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t first = (begin + page - 1) & ~(page - 1);
  const std::uintptr_t last = (begin + bytes) & ~(page - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// A std::vector block is advised for huge pages from this size: it then holds at least one
/// whole aligned 2 MiB page.
inline constexpr std::size_t huge_advice_from = std::size_t{4} << 20;

/// The whole aligned 2 MiB pages of a std::vector's block that reserve_huge advises: [first,
/// last), empty (first == last) when the block is under huge_advice_from.
struct HugeInterior {
  std::uintptr_t first, last;
};
template <class T>
HugeInterior huge_interior(const std::vector<T>& v) noexcept {
  constexpr std::uintptr_t huge = std::uintptr_t{1} << 21;
  const std::size_t bytes = v.capacity() * sizeof(T);
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1), last = (begin + bytes) & ~(huge - 1);
  if (bytes < huge_advice_from || last <= first) return {begin, begin};
  return {first, last};
}

template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const HugeInterior h = huge_interior(v);
  if (h.last > h.first) madvise(reinterpret_cast<void*>(h.first), h.last - h.first, MADV_HUGEPAGE);
#endif
}

/// reserve_huge for a vector whose first n elements are about to be written (a resize, an
/// assign, a fill to n): the head and tail of the block that huge pages leave out are mapped
/// at once (populate_pages) instead of faulting page by page; a block too small for huge pages
/// is mapped whole. Not for a reservation that may stay unused.
template <class T>
void reserve_huge_to_write(std::vector<T>& v, std::size_t n) {
  reserve_huge(v, n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::size_t bytes = n * sizeof(T), size = v.size() * sizeof(T);  // [0, size) is mapped
  if (bytes <= size || bytes < (std::size_t{1} << 16)) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t from = begin + size, to = begin + bytes;
  const auto populate = [](std::uintptr_t a, std::uintptr_t b) {
    if (b > a) populate_pages(reinterpret_cast<void*>(a), b - a);
  };
  const HugeInterior h = huge_interior(v);
  if (h.last > h.first) {
    populate(from, std::min(h.first, to));
    populate(std::max(h.last, from), to);
  } else {
    populate(from, to);
  }
#endif
}

/// An allocator for the sweep's internal arrays. On Linux, blocks of 256 KiB or more are mapped
/// directly (so they go back to the system when freed, and leave no heap fragments), aligned to
/// 2 MiB and advised for huge pages, so no 4 KiB fault is taken at their head: a block under
/// 2 MiB becomes one huge page, a larger one is advised whole when rounding it up to 2 MiB
/// wastes at most an eighth of it, else up to its last whole 2 MiB (its tail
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
      // The tail past the last whole 2 MiB goes in a huge page too when that wastes at most an
      // eighth of the block: faulted in small pages it would cost up to 4 ms under a hypervisor.
      const std::size_t advised = bytes < huge || rounded - bytes <= bytes / 8 ? rounded : bytes & ~(huge - 1);
      madvise(p, advised, MADV_HUGEPAGE);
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
