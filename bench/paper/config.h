// SPDX-License-Identifier: MIT
// sweepcircle_paper: what to run, from the command line (the options are listed at the top of
// paper.cpp). The defaults are the full reproduction; --quick shrinks every size for a smoke run.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

namespace sweepcircle::bench {

/// The names --sections accepts, in the order the sections run and appear in paper.md.
extern const std::vector<std::string> all_sections;

struct Config {
  bool quick = false;
  std::string out = "bench/results";
  std::set<std::string> sections{all_sections.begin(), all_sections.end()};
  std::vector<std::size_t> sizes = {100000, 500000, 1000000};
  int reps = 3;
  std::size_t growth_max = 10000000;
  std::size_t exact_max = 100000;
  int exact_reps = 1;  // ExactKernel<> is slow (GMP rationals for every predicate)
  std::size_t stats_n = 1000000;
  std::size_t grid_n = 1000000;
  std::vector<std::size_t> k_sizes = {100000, 500000, 1000000};
  std::size_t frontier_n = std::size_t{1} << 20;
  /// The largest boundary set in Tables 1 and 3 (no cap by default: with the guarantee they are
  /// no slower per point than the other families).
  std::size_t boundary_max = 10000000;
  /// Table 4: the paper's five sizes, then on to 4e6.
  std::vector<std::size_t> table4_sizes = {102213, 150763, 259607, 376908, 501027, 1000000, 2000000, 4000000};
  unsigned timeout = 900;
};

/// The configuration argv asks for; throws, with a message for the user, on a bad option.
Config parse_config(int argc, char** argv);

}  // namespace sweepcircle::bench
