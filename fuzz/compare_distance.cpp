// SPDX-License-Identifier: MIT
// Fuzz target: AdaptiveKernel::compare_distance must give the exact sign (fuzz::ReferenceKernel,
// fuzz_input.h) on every finite input. Decoding modes: fuzz_input.h.
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepcircle;
  const auto d = fuzz::decode<3, fuzz::Variety::equidistant>(data, size);
  if (!d.finite()) return 0;  // outside the predicates' contract
  const Sign adaptive = AdaptiveKernel::compare_distance(d.p2(0), d.p2(1), d.p2(2));
  const Sign exact = fuzz::ReferenceKernel::compare_distance(d.p2(0), d.p2(1), d.p2(2));
  if (adaptive != exact)
    fuzz::report_mismatch("compare_distance (AdaptiveKernel vs the exact reference)", d,
                          static_cast<int>(adaptive), static_cast<int>(exact));
  // The public free function is the same predicate.
  const Sign free_function = sweepcircle::compare_distance(d.p2(0), d.p2(1), d.p2(2));
  if (free_function != adaptive)
    fuzz::report_mismatch("compare_distance (free function)", d, static_cast<int>(free_function),
                          static_cast<int>(adaptive));
  // The stage that decided; a filter decision must be the plain float determinant's sign.
  AdaptiveStage stage{};
  const Sign staged = AdaptiveKernel::compare_distance(d.p2(0), d.p2(1), d.p2(2), stage);
  fuzz::check_stage("compare_distance", d, staged, adaptive, stage,
                    FloatKernel::compare_distance(d.p2(0), d.p2(1), d.p2(2)), exact);
  return 0;
}
