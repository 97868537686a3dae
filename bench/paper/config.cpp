// SPDX-License-Identifier: MIT
#include "config.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sweepcircle::bench {

const std::vector<std::string> all_sections = {"table1", "table2", "table3", "table4", "counts",
                                               "ksweep", "frontier", "growth"};

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

std::size_t parse_count(const std::string& s) {
  std::size_t used = 0;
  const double v = std::stod(s, &used);  // accepts 1e6
  if (used != s.size() || !(v >= 1) || v > 4e9 || v != std::floor(v))
    throw std::invalid_argument("not a point count: '" + s + "'");
  return static_cast<std::size_t>(v);
}

std::vector<std::size_t> parse_counts(const std::string& s) {
  std::vector<std::size_t> v;
  for (const std::string& p : split(s, ',')) v.push_back(parse_count(p));
  if (v.empty()) throw std::invalid_argument("empty size list");
  return v;
}

}  // namespace

Config parse_config(int argc, char** argv) {
  Config c;
  std::vector<std::string> a(argv + 1, argv + argc);
  // --quick first, so explicit options given with it still win.
  if (std::find(a.begin(), a.end(), "--quick") != a.end()) {
    c.quick = true;
    c.sizes = {2000, 10000};
    c.reps = 2;
    c.growth_max = 30000;
    c.table4_sizes = {2000, 10000};
    c.exact_max = 10000;
    c.stats_n = 10000;
    c.grid_n = 900;  // a 30 x 30 grid
    c.k_sizes = {5000};
    c.frontier_n = 4096;
    c.timeout = 120;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto value = [&]() -> std::string {
      if (i + 1 >= a.size()) throw std::invalid_argument(a[i] + " needs a value");
      return a[++i];
    };
    if (a[i] == "--quick") continue;
    if (a[i] == "--out") c.out = value();
    else if (a[i] == "--sections") {
      c.sections.clear();
      for (const std::string& s : split(value(), ',')) {
        if (std::find(all_sections.begin(), all_sections.end(), s) == all_sections.end())
          throw std::invalid_argument("unknown section '" + s + "'");
        c.sections.insert(s);
      }
    } else if (a[i] == "--sizes") c.sizes = parse_counts(value());
    else if (a[i] == "--reps") c.reps = static_cast<int>(parse_count(value()));
    else if (a[i] == "--growth-max") c.growth_max = parse_count(value());
    else if (a[i] == "--exact-max") c.exact_max = parse_count(value());
    else if (a[i] == "--exact-reps") c.exact_reps = static_cast<int>(parse_count(value()));
    else if (a[i] == "--stats-n") c.stats_n = parse_count(value());
    else if (a[i] == "--grid-n") c.grid_n = parse_count(value());
    else if (a[i] == "--k-sizes") c.k_sizes = parse_counts(value());
    else if (a[i] == "--frontier-n") c.frontier_n = parse_count(value());
    else if (a[i] == "--boundary-max") c.boundary_max = parse_count(value());
    else if (a[i] == "--table4-sizes") c.table4_sizes = parse_counts(value());
    else if (a[i] == "--timeout") c.timeout = static_cast<unsigned>(parse_count(value()));
    else throw std::invalid_argument("unknown option '" + a[i] + "'");
  }
  if (c.sizes.size() > 0 && *std::max_element(c.sizes.begin(), c.sizes.end()) > 10000000)
    throw std::invalid_argument("sizes above 1e7 are not supported");
  return c;
}

}  // namespace sweepcircle::bench
