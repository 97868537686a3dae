// SPDX-License-Identifier: MIT
// Tests of detail/huge_pages.h: the reservations keep what a vector holds, give the capacity
// asked for, and reserve_huge_to_write maps the pages it promises before any write (where the
// kernel has MADV_POPULATE_WRITE: Linux 5.14, probed on a scratch mapping).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <vector>

#include <sweepcircle/detail/huge_pages.h>
#include <sweepcircle/detail/mesh.h>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace {

using sweepcircle::detail::huge_vector;
using sweepcircle::detail::reserve_huge;
using sweepcircle::detail::reserve_huge_to_write;

#if defined(__linux__)
#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23
#endif
bool kernel_populates() {
  const long page = sysconf(_SC_PAGESIZE);
  void* p = mmap(nullptr, static_cast<std::size_t>(page), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) return false;
  const bool ok = madvise(p, static_cast<std::size_t>(page), MADV_POPULATE_WRITE) == 0;
  munmap(p, static_cast<std::size_t>(page));
  return ok;
}

// The resident pages among the whole pages of [begin, begin + bytes).
std::size_t resident_pages(const void* begin, std::size_t bytes) {
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto b = reinterpret_cast<std::uintptr_t>(begin);
  const std::uintptr_t first = (b + page - 1) & ~(page - 1), last = (b + bytes) & ~(page - 1);
  if (last <= first) return 0;
  std::vector<unsigned char> in((last - first) / page);
  if (mincore(reinterpret_cast<void*>(first), last - first, in.data()) != 0) return 0;
  std::size_t count = 0;
  for (const unsigned char c : in) count += c & 1;
  return count;
}

// First in the file: before the other tests free big blocks that the heap could hand out again,
// already resident.
TEST(HugePages, ReserveToWriteMapsTheBlockBeforeAnyWrite) {
  if (!kernel_populates()) {
    // Before Linux 5.14 the call is only a hint that does nothing: nothing to check beyond the
    // contents (tested above). Say so rather than pass silently.
    std::printf("MADV_POPULATE_WRITE not supported by this kernel: residency not checked\n");
    return;
  }
  // 1.5 MiB: below the huge-page threshold, so every whole page is populated.
  std::vector<std::uint32_t> v;
  const std::size_t n = 3 * (std::size_t{1} << 17);
  reserve_huge_to_write(v, n);
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t whole = n * sizeof(std::uint32_t) / page - 1;  // the whole pages inside
  EXPECT_GE(resident_pages(v.data(), n * sizeof(std::uint32_t)), whole);
}

// The mesh maps its reserved arrays a stretch at a time as triangles come: the pages of the
// first triangles are resident, those far beyond them are not (the peak of an input that
// switches algorithms is not raised by a reservation mapped in advance).
TEST(HugePages, MeshMapsItsArraysAsTrianglesCome) {
  if (!kernel_populates()) {
    std::printf("MADV_POPULATE_WRITE not supported by this kernel: residency not checked\n");
    return;
  }
  sweepcircle::detail::Mesh mesh;
  const std::size_t reserved = std::size_t{3} << 21;  // entries: 24 MiB per array
  mesh.tri.reserve(reserved);  // plain reserve: no huge-page advice, every page small
  mesh.half.reserve(reserved);
  for (std::uint32_t t = 0; t < 10; ++t) mesh.add_triangle(3 * t, 3 * t + 1, 3 * t + 2, sweepcircle::detail::none,
                                                           sweepcircle::detail::none, sweepcircle::detail::none);
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t stretch = 4 * (std::size_t{1} << 16);  // bytes mapped ahead (mesh.h)
  for (const std::uint32_t* a : {mesh.tri.data(), mesh.half.data()}) {
    EXPECT_GE(resident_pages(a, stretch), stretch / page - 1);
    // Past 8 MiB: beyond any huge page the first stretch could fall in under THP "always".
    EXPECT_EQ(resident_pages(reinterpret_cast<const char*>(a) + (std::size_t{8} << 20), std::size_t{8} << 20), 0u);
  }
}
#endif

// Sizes around the thresholds: under 64 KiB (nothing populated), under 8 MiB (no huge pages:
// populated whole), over 8 MiB (head and tail populated), and an odd tail.
const std::size_t sizes[] = {100, 20000, 300000, 2500001, 3000000};

TEST(HugePages, ReservationsKeepTheContentsAndGiveTheCapacity) {
  for (const std::size_t n : sizes) {
    for (const std::size_t kept : {std::size_t{0}, std::size_t{7}, n / 3}) {
      std::vector<std::uint32_t> a(kept), b(kept);
      for (std::size_t i = 0; i < kept; ++i) a[i] = b[i] = static_cast<std::uint32_t>(i * 2654435761u);
      reserve_huge(a, n);
      reserve_huge_to_write(b, n);
      ASSERT_GE(a.capacity(), n);
      ASSERT_GE(b.capacity(), n);
      ASSERT_EQ(b.size(), kept);
      for (std::size_t i = 0; i < kept; ++i) ASSERT_EQ(a[i], b[i]) << "n " << n << " kept " << kept << " at " << i;
      b.resize(n, 5);  // the populated pages read as what is written
      for (std::size_t i = kept; i < n; i += 997) ASSERT_EQ(b[i], 5u);
      ASSERT_EQ(b[n - 1], 5u);
    }
  }
}

TEST(HugePages, AllocatorBlocksHoldEveryElement) {
  // Blocks whose rounding to 2 MiB wastes at most an eighth (advised whole) and more (advised
  // up to their last whole 2 MiB), and small ones from std::allocator.
  for (const std::size_t n : {std::size_t{10}, std::size_t{70000}, std::size_t{600000}, std::size_t{1048000},
                              std::size_t{2200000}, std::size_t{4000000}}) {
    huge_vector<std::uint32_t> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint32_t>(i ^ 0x5a5a5a5au);
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(v[i], static_cast<std::uint32_t>(i ^ 0x5a5a5a5au)) << n;
  }
}


}  // namespace
