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
#pragma once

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
