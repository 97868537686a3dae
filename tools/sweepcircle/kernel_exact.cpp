// SPDX-License-Identifier: MIT
#include "kernels.h"

namespace sweepcircle {
namespace cli {

Triangulation triangulate_exact(const Point2* points, std::size_t n, const Options& options) {
  return triangulate<ExactKernel<>>(points, n, options);
}

}  // namespace cli
}  // namespace sweepcircle
