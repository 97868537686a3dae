// SPDX-License-Identifier: MIT
// What the in-process benchmarks (bench/outlines, bench/verify) share: the process's CPU clock,
// the median of repeated runs, and their command line (families x sizes x repetitions).
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

namespace sweepcircle_bench {

/// User + system CPU seconds of this process so far.
inline double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

/// "a,b,,c" -> {"a", "b", "c"}.
inline std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

/// The runs a program makes: every family at every size, each `reps` times.
struct Runs {
  std::vector<std::string> families;
  std::vector<std::size_t> sizes;
  int reps;
};

/// Reads --quick (2,000 and 20,000 points, one repetition), --sizes 1e4,1e5, --reps N and
/// --families a,b into `runs`; any other argument goes to `other(argument, value)` (value()
/// takes the next argument), which returns false when it does not know it.
template <class Other>
void parse_runs(int argc, char** argv, Runs& runs, const char* source_file, Other other) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--quick") {
      runs.sizes = {2000, 20000};
      runs.reps = 1;
    } else if (a == "--sizes") {
      runs.sizes.clear();
      for (const std::string& s : split_commas(value())) runs.sizes.push_back(static_cast<std::size_t>(std::stod(s)));
    } else if (a == "--reps") {
      runs.reps = std::max(1, std::stoi(value()));
    } else if (a == "--families") {
      runs.families = split_commas(value());
    } else if (!other(a, value)) {
      throw std::invalid_argument("unknown argument '" + a + "' (see the header of " + source_file + ")");
    }
  }
}

}  // namespace sweepcircle_bench
