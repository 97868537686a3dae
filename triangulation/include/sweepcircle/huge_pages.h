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

}  // namespace detail
}  // namespace sweepcircle
