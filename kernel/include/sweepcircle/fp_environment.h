// SPDX-License-Identifier: MIT
// sweepcircle: what the predicates assume of floating-point arithmetic, checked at compile time.
//
// Every error bound and error-free transformation in this library assumes IEEE-754 binary64 with
// round-to-nearest-even, evaluated in double precision (FLT_EVAL_METHOD == 0, as with SSE2 on
// x86-64), and no re-association or contraction by the compiler. Hence:
//  - -ffast-math (and its parts -funsafe-math-optimizations, -fassociative-math) is refused;
//  - x87 extended-precision evaluation is refused;
//  - contraction of a*b+c into an FMA is turned off for the kernel's users by the CMake target
//    (-ffp-contract=off), and by the pragma below for compilers that honour it;
//  - std::fma is called explicitly where a fused operation is wanted (two_product).
// The rounding mode must be the default round-to-nearest at run time; code that changes it with
// fesetround must restore it before calling a predicate.
//
// The library is C++17 (inline variables, if constexpr, hexadecimal floating literals); an older
// standard gets one clear message here, the first header every public header reaches, rather
// than "exponent has no digits" from the first hexadecimal literal.
#pragma once

#if defined(_MSVC_LANG)  // MSVC keeps __cplusplus at 199711L unless /Zc:__cplusplus
#define SWEEPCIRCLE_CPLUSPLUS _MSVC_LANG
#else
#define SWEEPCIRCLE_CPLUSPLUS __cplusplus
#endif
#if SWEEPCIRCLE_CPLUSPLUS < 201703L
#error "sweepcircle needs C++17 (compile with -std=c++17 or later, or link the CMake targets, which ask for it)"
#endif

#include <cfloat>
#include <limits>

#if defined(__FAST_MATH__)
#error "sweepcircle: -ffast-math breaks exact predicates; build without it"
#endif
#if defined(__ASSOCIATIVE_MATH__)
#error "sweepcircle: -fassociative-math breaks exact predicates; build without it"
#endif
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
#error "sweepcircle: predicates need double evaluated in double precision (FLT_EVAL_METHOD == 0, e.g. SSE2)"
#endif

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

static_assert(std::numeric_limits<double>::is_iec559, "sweepcircle needs IEEE-754 doubles");
static_assert(std::numeric_limits<double>::digits == 53, "sweepcircle needs binary64 doubles");
static_assert(std::numeric_limits<double>::radix == 2, "sweepcircle needs binary doubles");
static_assert(std::numeric_limits<double>::round_style == std::round_to_nearest,
              "sweepcircle needs round-to-nearest");
