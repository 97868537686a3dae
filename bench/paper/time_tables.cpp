// SPDX-License-Identifier: MIT
// Tables 1-4: times per family, size and algorithm (1, with the boundary sets of 4), on tilted
// grids (2), per phase (3), and the boundary sets at the paper's Table 4 sizes (4).
#include <algorithm>
#include <array>
#include <cmath>

#include "format.h"
#include "sections.h"
#include "summary.h"

namespace sweepcircle::bench {
namespace {

std::string algo_label(const std::string& a) {
  if (a == "adaptive") return "sweepcircle AdaptiveKernel";
  if (a == "exact") return "sweepcircle ExactKernel<>";
  if (a == "float") return "sweepcircle FloatKernel";
  if (a == "counting") return "sweepcircle Counting<Adaptive>";
  if (a == "cgal") return "CGAL DT2<Epick>";
  return a;
}

}  // namespace

void Paper::table1() {
  const std::vector<std::string> families = {"uniform", "gaussian", "clusters", "boundary"};
  const std::vector<std::string> algos = {"adaptive", "exact", "float", "cgal"};
  begin("Tables 1 and 4: total time, no I/O");
  for (const std::string& family : families)
    for (std::size_t n : c_.sizes)
      for (int rep = 0; rep < c_.reps; ++rep)
        for (std::size_t j = 0; j < algos.size(); ++j) {
          const std::string& algo = algos[(j + static_cast<std::size_t>(rep)) % algos.size()];
          if (algo == "exact" && (n > c_.exact_max || rep >= c_.exact_reps)) continue;
          if (family == "boundary" && n > c_.boundary_max) continue;
          Spec s = spec(algo, family, n, rep);
          s.verify = rep == 0 && algo != "cgal";
          r_.run("table1", rep, s);
        }
  md += "Wall-clock seconds of the triangulate() call (sweepcircle) or of `dt.insert(begin, end)` "
        "(CGAL), each run in a fresh process (cold: memory first touched during the run), "
        "median (min–max) of " + std::to_string(c_.reps) +
        " point sets per row (seeds 1.." + std::to_string(c_.reps) +
        "); all algorithms run on the same set one after the other, in rotated order "
        "(warm runs: see the growth section). Boundary sets up to n = " +
        grouped_digits(c_.boundary_max) + ". ExactKernel<>: " +
        std::to_string(c_.exact_reps) + " run(s), up to n = " + grouped_digits(c_.exact_max) + ". Peak: whole-process ru_maxrss / n (includes the input "
        "points, 16 B/point). ✗invalid: verify found violations.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const std::string& family : families)
    for (std::size_t n : c_.sizes) {
      const Summary base = summarize(select(r_, match("table1", "adaptive", family, n)));
      for (const std::string& algo : algos) {
        const auto recs = select(r_, match("table1", algo, family, n));
        if (recs.empty()) continue;
        const Summary t = summarize(recs);
        const Summary cpu = summarize(recs, "cpu");
        const Summary base_cpu = summarize(select(r_, match("table1", "adaptive", family, n)), "cpu");
        const Summary peak = summarize(recs, "maxrss_kb", 1024.0 / static_cast<double>(n));
        rows.push_back({family == "boundary" ? "boundary (T4)" : family, grouped_digits(n),
                        algo_label(algo), cell(t), fixed(t.median / static_cast<double>(n) * 1e9, 0),
                        fmt(cpu.median), fixed(t.median / base.median, 2), fixed(cpu.median / base_cpu.median, 2),
                        fixed(peak.median, 0)});
      }
    }
  md += table({"set", "n", "algorithm", "wall s", "ns/point", "CPU s", "÷ adaptive",
               "CPU ÷ adaptive", "peak B/point"},
              rows);
  // The compact view: ratio of each algorithm's median to sweepcircle-adaptive's.
  std::vector<std::string> head = {"algorithm"};
  for (const std::string& family : families)
    for (std::size_t n : c_.sizes) head.push_back(family.substr(0, 4) + " " + size_name(n));
  for (const std::string key : {"wall", "cpu"}) {
    md += std::string("\nRatio of median ") + (key == "wall" ? "wall" : "CPU") +
          " times to sweepcircle-adaptive's (> 1: slower than adaptive):\n\n";
    rows.clear();
    for (const std::string& algo : algos) {
      std::vector<std::string> row = {algo_label(algo)};
      for (const std::string& family : families)
        for (std::size_t n : c_.sizes) {
          const Summary base = summarize(select(r_, match("table1", "adaptive", family, n)), key);
          const Summary t = summarize(select(r_, match("table1", algo, family, n)), key);
          row.push_back(t.runs ? fixed(t.median / base.median, 2) : "—");
        }
      rows.push_back(row);
    }
    md += table(head, rows);
  }
  check_triangle_counts("table1");
  end();
}

void Paper::table4() {
  const std::vector<std::string> algos = {"adaptive", "float", "cgal"};
  begin("Table 4: boundary point sets at the paper's sizes and on to " + grouped_digits(c_.table4_sizes.back()));
  for (std::size_t n : c_.table4_sizes) {
    for (int rep = 0; rep < c_.reps; ++rep)
      for (std::size_t j = 0; j < algos.size(); ++j) {
        const std::string& algo = algos[(j + static_cast<std::size_t>(rep)) % algos.size()];
        Spec s = spec(algo, "boundary", n, rep);
        s.verify = rep == 0 && algo != "cgal";
        r_.run("table4", rep, s);
      }
    Spec s = spec("adaptive", "boundary", n, 0);
    s.stats = true;
    r_.run("table4-stats", 0, s);
  }
  // The paper's Table 4 (CPU s on its machine): n, CGAL, SC.
  const std::vector<std::array<double, 3>> paper = {
      {102213, 4.48, 0.38}, {150763, 8.03, 0.54}, {259607, 18.5, 1.12}, {376908, 32, 1.69}, {501027, 57, 2.03}};
  md += "CPU seconds (median (min–max) of " + std::to_string(c_.reps) +
        " point sets, seeds 1.." + std::to_string(c_.reps) +
        ", each run in a fresh process) and CPU ns per point; work per site and the path from one "
        "run with statistics (seed 1). The paper's columns are its own CPU seconds on its 2011 "
        "machine and CGAL version: compare the ratios, not the seconds.\n\n";
  std::vector<std::vector<std::string>> rows;
  DataFile dat(c_.out + "/table4.dat", "# n adaptive_cpu_ns_per_pt float_cpu_ns_per_pt cgal_cpu_ns_per_pt");
  for (std::size_t n : c_.table4_sizes) {
    const Summary a = summarize(select(r_, match("table4", "adaptive", "boundary", n)), "cpu");
    const Summary f = summarize(select(r_, match("table4", "float", "boundary", n)), "cpu");
    const Summary g = summarize(select(r_, match("table4", "cgal", "boundary", n)), "cpu");
    const auto st = select(r_, match("table4-stats", "adaptive", "boundary", n));
    std::string work = "—", path = "—";
    if (!st.empty() && st[0]->result.ok) {
      const Result& r = st[0]->result;
      const double sites = r.get("st_sites");
      work = fixed(r.get("st_incircle") / sites, 2) + " / " + fixed(r.get("st_flips") / sites, 2);
      path = r.get("st_incremental") == 0 ? "sweep"
             : r.get("st_switched") > 0   ? "incremental after " + grouped_digits(static_cast<std::size_t>(r.get("st_switched")))
                                          : "incremental";
    }
    std::string paper_cgal = "—", paper_sc = "—", paper_ratio = "—";
    for (const auto& row : paper)
      if (static_cast<std::size_t>(row[0]) == n)
        paper_cgal = fmt(row[1]), paper_sc = fmt(row[2]), paper_ratio = fixed(row[1] / row[2], 1);
    const double per = 1e9 / static_cast<double>(n);
    rows.push_back({grouped_digits(n), cell(a), fixed(a.median * per, 0), cell(f), cell(g), fixed(g.median * per, 0),
                    fixed(g.median / a.median, 2), work, path, paper_cgal, paper_sc, paper_ratio});
    dat.row() << n << ' ' << a.median * per << ' ' << f.median * per << ' ' << g.median * per << '\n';
  }
  md += table({"n", "sweepcircle CPU s", "ns/pt", "float kernel CPU s", "CGAL CPU s", "CGAL ns/pt",
               "CGAL ÷ sweepcircle", "in-circle / flips per site", "path", "paper: CGAL s", "paper: SC s",
               "paper: CGAL ÷ SC"},
              rows);
  check_triangle_counts("table4");
  end();
}

void Paper::table2() {
  const std::vector<double> tilts = {0, 10, 20, 30, 40, 45, 50, 60, 70, 80, 89.5};
  const std::vector<std::string> algos = {"adaptive", "float", "cgal"};
  const std::size_t side = static_cast<std::size_t>(std::ceil(std::sqrt(double(c_.grid_n))));
  const int reps = std::max(1, std::min(c_.reps, 2));
  begin("Table 2: " + grouped_digits(c_.grid_n) + " points on " + std::to_string(side) + "×" +
        std::to_string(side) + " grids tilted by k degrees");
  for (double tilt : tilts) {
    for (int rep = 0; rep < reps; ++rep)
      for (std::size_t j = 0; j < algos.size(); ++j) {
        const std::string& algo = algos[(j + static_cast<std::size_t>(rep)) % algos.size()];
        Spec s = spec(algo, "grid", c_.grid_n, 0);  // one grid per angle: same set each rep
        s.tilt = tilt;
        s.verify = rep == 0 && algo != "cgal";
        r_.run("table2", rep, s);
      }
    Spec s = spec("adaptive", "grid", c_.grid_n, 0);
    s.tilt = tilt;
    s.stats = true;
    r_.run("table2-stats", 0, s);
  }
  md += "Wall seconds, median (min–max) of " + std::to_string(reps) +
        " runs on the same grid (rounded after rotation, shuffled). Flips and legalized "
        "triangles from a separate run with statistics.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (double tilt : tilts) {
    const Summary a = summarize(select(r_, match("table2", "adaptive", "grid", c_.grid_n, tilt)));
    const Summary f = summarize(select(r_, match("table2", "float", "grid", c_.grid_n, tilt)));
    const Summary g = summarize(select(r_, match("table2", "cgal", "grid", c_.grid_n, tilt)));
    const auto st = select(r_, match("table2-stats", "adaptive", "grid", c_.grid_n, tilt));
    std::string flips = "—", legal = "—";
    if (!st.empty() && st[0]->result.ok) {
      const double sites = st[0]->result.get("st_sites");
      flips = fixed(st[0]->result.get("st_flips") / sites, 3);
      legal = grouped_digits(static_cast<std::size_t>(st[0]->result.get("st_legalized")));
    }
    rows.push_back({fmt(tilt), cell(a), cell(f), cell(g), fixed(g.median / a.median, 2),
                    flips, legal});
  }
  md += table({"tilt °", "sweepcircle adaptive s", "sweepcircle float s", "CGAL s",
               "CGAL ÷ adaptive", "flips/site", "legalized triangles"},
              rows);
  check_triangle_counts("table2");
  end();
}

void Paper::table3() {
  begin("Table 3 / Figure 15: time per phase (sweepcircle, AdaptiveKernel, with statistics)");
  const int reps = std::max(1, std::min(c_.reps, 3));
  std::vector<std::pair<std::string, std::size_t>> cases;
  for (std::size_t n : c_.sizes) cases.push_back({"uniform", n});
  for (const std::string f : {"gaussian", "clusters", "boundary"})
    cases.push_back({f, f == "boundary" ? std::min(c_.sizes.back(), c_.boundary_max) : c_.sizes.back()});
  for (const auto& [family, n] : cases)
    for (int rep = 0; rep < reps; ++rep) {
      Spec s = spec("adaptive", family, n, rep);
      s.stats = true;
      r_.run("table3", rep, s);
    }
  md += "Stats::seconds_* (initialization: pole, polar keys and sort; triangulation: the sweep; "
        "finalization: hull completion), median of " + std::to_string(reps) +
        " runs; \"call\" is the wall time of the whole triangulate() call (also input checks, "
        "duplicate merging, output). The paper (Table 3, uniform, 1e6): initialization 1.327 s, "
        "triangulation 3.00 s = 31 % / 69 %.\n\n";
  std::vector<std::vector<std::string>> rows;
  DataFile dat(c_.out + "/phases.dat", "# label init_s triangulation_s finalization_s other_s");
  for (const auto& [family, n] : cases) {
    const auto recs = select(r_, match("table3", "adaptive", family, n));
    const double init = summarize(recs, "st_sec_init").median;
    const double tri = summarize(recs, "st_sec_tri").median;
    const double fin = summarize(recs, "st_sec_fin").median;
    const double call = summarize(recs).median;
    const double other = call - init - tri - fin;
    auto pct = [call](double v) { return fixed(100 * v / call, 0) + " %"; };
    rows.push_back({family, grouped_digits(n), fmt(init), fmt(tri), fmt(fin), fmt(call),
                    pct(init), pct(tri), pct(fin), pct(other)});
    if (std::isfinite(init))
      dat.row() << '"' << family << ' ' << size_name(n) << "\" " << init << ' ' << tri << ' ' << fin
        << ' ' << std::max(0.0, other) << '\n';
  }
  md += table({"set", "n", "init s", "triangulation s", "finalization s", "call s", "init",
               "triangulation", "finalization", "rest of call"},
              rows);
  md += "\nPlot: `phases.svg`.\n";
  end();
}

}  // namespace sweepcircle::bench
