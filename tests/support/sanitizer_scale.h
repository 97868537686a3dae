// SPDX-License-Identifier: MIT
// Test support: smaller problem sizes when built with AddressSanitizer (CI runs the suite twice,
// once in Release and once under ASan+UBSan, which is about 10x slower).
#pragma once

#include <cstddef>

namespace sweepcircle_test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool under_sanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
inline constexpr bool under_sanitizer = true;
#else
inline constexpr bool under_sanitizer = false;
#endif
#else
inline constexpr bool under_sanitizer = false;
#endif

/// n in Release; n / 10 (at least 1) under sanitizers.
inline std::size_t scaled(std::size_t n) { return under_sanitizer ? (n / 10 > 0 ? n / 10 : 1) : n; }

}  // namespace sweepcircle_test
