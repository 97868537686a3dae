// SPDX-License-Identifier: MIT
// Tables 5-8: the machine-independent counts per site (flips, searches, in-circle tests, where the
// triangles come from, predicate calls), beside the paper's published figures.
#include <algorithm>
#include <cmath>
#include <map>

#include "format.h"
#include "sections.h"
#include "summary.h"

namespace sweepcircle::bench {
namespace {

// The paper's published figures used beside ours (Section 4; Tables 5-8 are machine-independent
// counts, so they compare directly).
struct PaperCounts {
  const char* family;
  double triangles, legal_first, legal_second;  // Table 5
  double table_search, list_search;             // Table 6 (sweep circle)
  double incircle, flips;                       // Table 7 (sweep circle)
  double dwyer_incircle;                        // Table 8
};
const PaperCounts paper_counts[] = {
    {"uniform", 1999912, 629966, 602052, 1.48, 5.24, 4.30, 0.602, 8.20},
    {"gaussian", 1967729, 604970, 571251, 1.67, 4.86, 4.19, 0.571, 9.3},
    {"clusters", 1998188, 635278, 606485, 1.15, 12.86, 4.31, 0.606, 10.8},
    {"grid-60", 1996002, 192695, 191411, 1.51, 2.96, 3.37, 0.191, 7.4},
};
const PaperCounts* paper_for(const std::string& label) {
  for (const PaperCounts& p : paper_counts)
    if (label == p.family) return &p;
  return nullptr;
}

}  // namespace

void Paper::counts() {
  struct Case {
    std::string label, family;
    double tilt;
  };
  const std::vector<Case> cases = {{"uniform", "uniform", 0},   {"gaussian", "gaussian", 0},
                                   {"clusters", "clusters", 0}, {"grid-60", "grid", 60},
                                   {"boundary", "boundary", 0}};
  const std::vector<std::string> basins = {"none", "angle", "ratio"};
  const std::size_t n = c_.stats_n;
  begin("Tables 5–8: counts per site at n = " + grouped_digits(n));
  auto run_case = [&](const Case& c, const std::string& algo, const std::string& basin) {
    Spec s = spec(algo, c.family, c.family == "boundary" ? std::min(n, c_.boundary_max) : n, 0);
    s.tilt = c.tilt;
    s.basin = basin;
    s.stats = true;
    s.verify = algo == "counting";
    r_.run("counts", 0, s);
  };
  std::map<std::string, std::map<std::string, const Record*>> st;  // label -> basin -> run
  std::map<std::string, const Record*> counted;
  for (const Case& c : cases) {
    for (const std::string& b : basins) run_case(c, "adaptive", b);
    run_case(c, "counting", "ratio");
  }
  // Looked up once all have run: records live in a vector that grows.
  for (const Case& c : cases) {
    for (const std::string& b : basins) {
      const auto recs = select(r_, [&](const Record& r) {
        return r.section == "counts" && r.spec.algo == "adaptive" && r.spec.family == c.family &&
               r.spec.tilt == c.tilt && r.spec.basin == b;
      });
      st[c.label][b] = recs.empty() ? nullptr : recs.back();
    }
    const auto recs = select(r_, [&](const Record& r) {
      return r.section == "counts" && r.spec.algo == "counting" && r.spec.family == c.family &&
             r.spec.tilt == c.tilt;
    });
    counted[c.label] = recs.empty() ? nullptr : recs.back();
  }
  auto get = [](const Record* r, const std::string& key) {
    return r && r->result.ok ? r->result.get(key, NAN) : NAN;
  };
  auto per_site = [&](const Record* r, const std::string& key) {
    return get(r, key) / get(r, "st_sites");
  };
  auto paper = [](const PaperCounts* p, double PaperCounts::*field, int decimals) {
    return p ? (decimals < 0 ? grouped_digits(static_cast<std::size_t>(p->*field))
                             : fixed(p->*field, decimals))
             : std::string("—");
  };

  md += "One run per row (seed 1), default k = ∛n; boundary at n = " +
        grouped_digits(std::min(n, c_.boundary_max)) + ". The paper's figures are for its own 1M "
        "point sets (Section 4.3); \"first\"/\"second\" heuristic = `BasinHeuristic::angle` / "
        "`BasinHeuristic::ratio`.\n\n";
  md += "**Table 5** — the paper's \"legalized triangles\" equal its flips (Table 5 = Table 7 "
        "flips/site × 10^6), so our flips (legalized edges) per basin heuristic are beside them; "
        "`Stats::legalized_triangles` (every triangle handed to legalization, which here is every "
        "new triangle) for the second heuristic:\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const Case& c : cases) {
    const PaperCounts* p = paper_for(c.label);
    const double flips_angle = get(st[c.label]["angle"], "st_flips");
    const double flips_ratio = get(st[c.label]["ratio"], "st_flips");
    rows.push_back({c.label, count_text(get(st[c.label]["ratio"], "triangles")),
                    count_text(get(st[c.label]["none"], "st_flips")), count_text(flips_angle),
                    count_text(flips_ratio), fixed(100 * (1 - flips_ratio / flips_angle), 1) + " %",
                    count_text(get(st[c.label]["ratio"], "st_legalized")),
                    paper(p, &PaperCounts::triangles, -1), paper(p, &PaperCounts::legal_first, -1),
                    paper(p, &PaperCounts::legal_second, -1)});
  }
  md += table({"set", "triangles", "flips, no basins", "flips, first (angle)",
               "flips, second (ratio)", "second saves", "legalized triangles (second)",
               "paper: triangles", "paper: first", "paper: second"},
              rows);

  md += "\n**Table 6** — frontier searches per site (second heuristic):\n\n";
  rows.clear();
  for (const Case& c : cases) {
    const PaperCounts* p = paper_for(c.label);
    const Record* r = st[c.label]["ratio"];
    const double t = per_site(r, "st_table"), l = per_site(r, "st_list");
    rows.push_back({c.label, count_text(get(r, "st_hash")), fixed(t, 2), fixed(l, 2), fixed(t + l, 2),
                    paper(p, &PaperCounts::table_search, 2), paper(p, &PaperCounts::list_search, 2)});
  }
  md += table({"set", "hash entries h", "table-search", "list-search", "total",
               "paper: table", "paper: list"},
              rows);

  md += "\n**Tables 7 and 8** — in-circle tests and flips (legalized edges) per site, second "
        "heuristic; time of the triangulation phase (this run, with statistics):\n\n";
  rows.clear();
  for (const Case& c : cases) {
    const PaperCounts* p = paper_for(c.label);
    const Record* r = st[c.label]["ratio"];
    rows.push_back({c.label, fixed(per_site(r, "st_incircle"), 3), fixed(per_site(r, "st_flips"), 3),
                    fmt(get(r, "st_sec_tri")), paper(p, &PaperCounts::incircle, 2),
                    paper(p, &PaperCounts::flips, 3), paper(p, &PaperCounts::dwyer_incircle, 2)});
  }
  md += table({"set", "in-circle/site", "flips/site", "triangulation s", "paper: InC",
               "paper: flips", "paper: Dwyer InC (T8)"},
              rows);

  md += "\n**Where the triangles come from and what the kernel is asked** — per site, second "
        "heuristic; predicate calls counted by `Counting<AdaptiveKernel>` (every call, "
        "including sorting tie repair and finalization):\n\n";
  rows.clear();
  for (const Case& c : cases) {
    const Record* r = st[c.label]["ratio"];
    const Record* k = counted[c.label];
    rows.push_back({c.label, count_text(get(r, "st_basins")), fixed(per_site(r, "st_walk"), 3),
                    fixed(per_site(r, "st_basin_triangles"), 3),
                    count_text(get(r, "st_final_triangles")),
                    fixed(per_site(k, "calls_orient2d"), 2), fixed(per_site(k, "calls_incircle"), 2),
                    fixed(per_site(k, "calls_compare_distance"), 3),
                    k && k->result.has("valid") ? (get(k, "valid") == 1 ? "yes" : "NO") : "—"});
  }
  md += table({"set", "basins", "walk triangles/site", "basin triangles/site",
               "finalization triangles", "orient2d calls/site", "incircle calls/site",
               "compare_distance calls/site", "verified"},
              rows);
  end();
}

}  // namespace sweepcircle::bench
