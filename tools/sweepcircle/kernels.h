// SPDX-License-Identifier: MIT
// The triangulation instantiated once per kernel the program offers, each in its own source.
#pragma once

#include <cstddef>

#include <sweepcircle/triangulation.h>

namespace sweepcircle {
namespace cli {

Triangulation triangulate_adaptive(const Point2* points, std::size_t n, const Options& options);
Triangulation triangulate_exact(const Point2* points, std::size_t n, const Options& options);
Triangulation triangulate_float(const Point2* points, std::size_t n, const Options& options);
#ifdef SWEEPCIRCLE_HAVE_CGAL
Triangulation triangulate_cgal(const Point2* points, std::size_t n, const Options& options);
#endif

}  // namespace cli
}  // namespace sweepcircle
