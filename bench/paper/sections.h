// SPDX-License-Identifier: MIT
// sweepcircle_paper: the sections of the paper's Section 4, each of which runs its measurements
// through the Runner and appends its markdown to md (and writes its gnuplot data files). One
// file per group: time_tables.cpp (Tables 1-4), count_tables.cpp (Tables 5-8), figures.cpp
// (Figures 11-13 and the growth and peak memory section); sections.cpp holds what they share.
#pragma once

#include <cstddef>
#include <string>

#include "config.h"
#include "runner.h"

namespace sweepcircle::bench {

class Paper {
 public:
  Paper(const Config& c, Runner& r) : c_(c), r_(r) {}

  std::string md;  // the results file, section by section

  void table1();
  /// Table 4 on its own: the boundary sets at the paper's sizes and beyond, beside CGAL and the
  /// paper's own CPU times (its machine, its CGAL), with the path the guarantee took.
  void table4();
  void table2();
  void table3();
  void counts();
  void ksweep();
  void frontier();
  void growth();

 private:
  /// One repetition's run: seed rep + 1, the configured timeout, everything else as Spec's.
  Spec spec(const std::string& algo, const std::string& family, std::size_t n, int rep) const;

  /// A section's heading, and the load average around it (the machine is shared).
  void begin(const std::string& title);
  void end();

  /// Every algorithm must produce as many triangles as CGAL on the same point set (2n - b - 2,
  /// whatever the triangulation): a cheap cross-check of each run against another program.
  void check_triangle_counts(const std::string& section);

  const Config& c_;
  Runner& r_;
  std::string load_;
};

}  // namespace sweepcircle::bench
