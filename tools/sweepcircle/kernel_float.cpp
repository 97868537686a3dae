// SPDX-License-Identifier: MIT
#include "kernels.h"

namespace sweepcircle {
namespace cli {

Triangulation triangulate_float(const Point2* points, std::size_t n, const Options& options) {
  return triangulate<FloatKernel>(points, n, options);
}

}  // namespace cli
}  // namespace sweepcircle
