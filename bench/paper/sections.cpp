// SPDX-License-Identifier: MIT
#include "sections.h"

#include <cstdint>
#include <cstdio>
#include <set>

#include "format.h"
#include "machine.h"

namespace sweepcircle::bench {

Spec Paper::spec(const std::string& algo, const std::string& family, std::size_t n, int rep) const {
  Spec s;
  s.algo = algo;
  s.family = family;
  s.n = n;
  s.seed = static_cast<std::uint64_t>(rep) + 1;
  s.timeout = c_.timeout;
  return s;
}

void Paper::begin(const std::string& title) {
  md += "\n## " + title + "\n\n";
  load_ = load_average();
  std::fprintf(stderr, "== %s\n", title.c_str());
}
void Paper::end() {
  md += "\nLoad average (1, 5, 15 min) before: " + load_ + "; after: " + load_average() + ".\n";
}

void Paper::check_triangle_counts(const std::string& section) {
  std::set<std::string> seen;
  int float_runs = 0, float_mismatches = 0;
  for (const Record& r : r_.records) {
    if (r.section != section || r.spec.algo == "cgal" || !r.result.ok) continue;
    for (const Record& g : r_.records) {
      if (g.section != section || g.spec.algo != "cgal" || !g.result.ok ||
          g.spec.family != r.spec.family || g.spec.n != r.spec.n || g.spec.seed != r.spec.seed ||
          g.spec.tilt != r.spec.tilt)
        continue;
      const bool same = g.result.get("triangles") == r.result.get("triangles");
      if (!robust(r.spec.algo)) {
        ++float_runs;
        float_mismatches += !same;
      } else if (!same) {
        const std::string m = section + ": " + r.spec.algo + " " + r.spec.family + " n=" +
                              std::to_string(r.spec.n) + " seed=" + std::to_string(r.spec.seed) +
                              " tilt=" + fmt(r.spec.tilt) + ": " + fmt(r.result.get("triangles"), 12) +
                              " triangles, CGAL " + fmt(g.result.get("triangles"), 12);
        if (seen.insert(m).second) {
          md += "\n**Triangle count differs from CGAL's**: " + m + "\n";
          r_.problems.push_back(m);
        }
      }
      break;
    }
  }
  if (float_runs)
    md += "\nFloatKernel: triangle count differs from CGAL's in " + std::to_string(float_mismatches) +
          " of " + std::to_string(float_runs) + " runs (expected: it is the non-robust baseline).\n";
}

}  // namespace sweepcircle::bench
