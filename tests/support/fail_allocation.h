// SPDX-License-Identifier: MIT
// Test support: allocation-failure injection. Replaces the global operator new (and new[], and
// the nothrow forms) with one that throws std::bad_alloc at a chosen allocation, so a test can
// make the k-th allocation of a call fail, for every k.
//
// The operators are defined in fail_allocation.cpp (replaceable operators may not be inline; in
// a file of their own g++ 12 does not see through them and report false -Warray-bounds in the
// library's std::vector code): add that file to the test's sources, and give that test an
// executable of its own.
#pragma once

namespace sweepcircle_test {

/// Allocations left before one fails; negative: never fail.
inline long allocations_left = -1;
/// Set when a failure was injected (reset it before arming).
inline bool allocation_failed = false;
/// Allocations made so far (successful or not), for tests that bound them.
inline long allocations_made = 0;

}  // namespace sweepcircle_test
