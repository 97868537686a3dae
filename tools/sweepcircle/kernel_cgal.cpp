// SPDX-License-Identifier: MIT
// --kernel cgal: CGAL's filtered exact predicates (Epick) behind the same algorithm.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <sweepcircle/cgal_kernel.h>

#include "kernels.h"

namespace sweepcircle {
namespace cli {

Triangulation triangulate_cgal(const Point2* points, std::size_t n, const Options& options) {
  return triangulate<CgalKernel<CGAL::Exact_predicates_inexact_constructions_kernel>>(points, n, options);
}

}  // namespace cli
}  // namespace sweepcircle
