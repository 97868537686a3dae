// SPDX-License-Identifier: MIT
// Fuzz target: AdaptiveKernel::insphere must give the exact sign (fuzz::ReferenceKernel,
// fuzz_input.h) on every finite input. Decoding modes: fuzz_input.h.
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepcircle;
  const auto d = fuzz::decode<5, fuzz::Variety::sphere>(data, size);
  if (!d.finite()) return 0;  // outside the predicates' contract
  const Sign adaptive = AdaptiveKernel::insphere(d.p3(0), d.p3(1), d.p3(2), d.p3(3), d.p3(4));
  const Sign exact = fuzz::ReferenceKernel::insphere(d.p3(0), d.p3(1), d.p3(2), d.p3(3), d.p3(4));
  if (adaptive != exact)
    fuzz::report_mismatch("insphere (AdaptiveKernel vs the exact reference)", d,
                          static_cast<int>(adaptive), static_cast<int>(exact));
  // The public free function is the same predicate.
  const Sign free_function = sweepcircle::insphere(d.p3(0), d.p3(1), d.p3(2), d.p3(3), d.p3(4));
  if (free_function != adaptive)
    fuzz::report_mismatch("insphere (free function)", d, static_cast<int>(free_function),
                          static_cast<int>(adaptive));
  // The stage that decided; a filter decision must be the plain float determinant's sign.
  AdaptiveStage stage{};
  const Sign staged = AdaptiveKernel::insphere(d.p3(0), d.p3(1), d.p3(2), d.p3(3), d.p3(4), stage);
  fuzz::check_stage("insphere", d, staged, adaptive, stage,
                    FloatKernel::insphere(d.p3(0), d.p3(1), d.p3(2), d.p3(3), d.p3(4)), exact);
  return 0;
}
