// SPDX-License-Identifier: MIT
// The sections drawn as plots: time and searches against k (Figures 11 and 12), the frontier's
// growth (Figure 13), and growth and peak memory from 1e3 to 1e7 points (growth.svg, memory.svg).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "format.h"
#include "sections.h"
#include "summary.h"

namespace sweepcircle::bench {

void Paper::ksweep() {
  begin("Figures 11 and 12: time and searches per site against k (uniform)");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t n : c_.k_sizes) {
    DataFile dat(c_.out + "/ksweep_" + std::to_string(n) + ".dat",
                 "# k h triangulation_s ns_per_point table_per_site list_per_site total_per_site");
    std::vector<double> ks;
    for (double k = 1; k <= static_cast<double>(n) / 8; k *= 2) ks.push_back(k);
    ks.push_back(std::cbrt(double(n)));
    ks.push_back(std::sqrt(double(n)));
    std::sort(ks.begin(), ks.end());
    for (double k : ks) {
      Spec s = spec("adaptive", "uniform", n, 0);
      s.k = k;
      s.stats = true;
      // The paper's algorithm alone: a tiny k scans many empty buckets per site, which the
      // guarantee's budget (Algorithm::automatic) would hand to the incremental insertion.
      s.path = "sweep";
      // Two runs, the faster kept: on a shared machine the minimum is the least disturbed.
      Result res = r_.run("ksweep", 0, s).result;  // copy: records may reallocate
      const Result again = r_.run("ksweep", 1, s).result;
      if (!res.ok || !again.ok) continue;
      if (again.get("st_sec_tri") < res.get("st_sec_tri")) res = again;
      const double sites = res.get("st_sites");
      const double t = res.get("st_table") / sites, l = res.get("st_list") / sites;
      const double tri = res.get("st_sec_tri");
      const std::string mark = k == std::cbrt(double(n)) ? " (∛n)" : k == std::sqrt(double(n)) ? " (√n)" : "";
      rows.push_back({grouped_digits(n), fmt(k, 4) + mark, count_text(res.get("st_hash")), fmt(tri),
                      fixed(res.get("wall") / double(n) * 1e9, 0), fixed(t, 2), fixed(l, 2),
                      fixed(t + l, 2)});
      dat.row() << k << ' ' << res.get("st_hash") << ' ' << tri << ' ' << res.get("wall") / double(n) * 1e9
          << ' ' << t << ' ' << l << ' ' << t + l << '\n';
    }
  }
  md += "Faster of two runs per k (seed 1), statistics on. \"triangulation s\" is the sweep phase "
        "(the paper's Figure 11); ns/point is the whole call; `Algorithm::sweep` (the paper's "
        "algorithm alone, no work budget). Plots: `ksweep_time.svg`, "
        "`ksweep_searches.svg`.\n\n";
  md += table({"n", "k", "h", "triangulation s", "ns/point", "table-search/site",
               "list-search/site", "total/site"},
              rows);
  end();
}

void Paper::frontier() {
  struct Case {
    std::string label, family;
    double tilt;
  };
  const std::vector<Case> cases = {{"uniform", "uniform", 0},
                                   {"gaussian", "gaussian", 0},
                                   {"clusters", "clusters", 0},
                                   {"grid-60", "grid", 60}};
  const std::size_t n = c_.frontier_n;
  begin("Figure 13: frontier size against swept points, n = " + grouped_digits(n));
  std::vector<std::vector<std::string>> rows;
  DataFile fits(c_.out + "/frontier_fit.dat", "# label a (f ~ a * i^(2/3))");
  for (const Case& c : cases) {
    const std::string file = c_.out + "/frontier_" + c.label + ".dat";
    std::remove(file.c_str());
    Spec s = spec("adaptive", c.family, n, 0);
    s.tilt = c.tilt;
    s.stats = true;
    s.frontier_file = file;
    const Result res = r_.run("frontier", 0, s).result;
    if (!res.ok) continue;
    std::vector<std::pair<double, double>> samples;
    {
      std::ifstream in(file);
      std::string line;
      while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream l(line);
        double i = 0, f = 0;
        if (l >> i >> f && i > 0) samples.push_back({i, f});
      }
    }
    // Keep the plot file small: at most ~2000 samples, spread evenly.
    const std::size_t stride = std::max<std::size_t>(1, samples.size() / 2000);
    {
      std::ofstream o(file);
      o << "# swept_points frontier_size (every " << stride << "th sample of "
        << samples.size() << ")\n";
      for (std::size_t i = 0; i < samples.size(); i += stride)
        o << samples[i].first << ' ' << samples[i].second << '\n';
    }
    const auto [a, rel] = fit_two_thirds(samples);
    fits.row() << c.label << ' ' << a << '\n';
    auto at = [&](double i) {
      for (const auto& [x, f] : samples)
        if (x >= i) return grouped_digits(static_cast<std::size_t>(f));
      return std::string("—");
    };
    rows.push_back({c.label, grouped_digits(samples.size()),
                    samples.empty() ? "—" : grouped_digits(static_cast<std::size_t>(samples.back().second)),
                    fixed(a, 3), fixed(100 * rel, 1) + " %", at(1 << 10), at(1 << 14), at(1 << 17),
                    at(double(n))});
  }
  md += "Stats::frontier_samples of one sweep (seed 1). Fit: least squares of f_i ≈ a·∛(i²) "
        "(the paper's leading term). Plot: `frontier.svg`.\n\n";
  md += table({"set", "samples", "final frontier", "a", "rel. rms error of fit", "f at 2^10",
               "f at 2^14", "f at 2^17", "f at n"},
              rows);
  end();
}

void Paper::growth() {
  std::vector<std::size_t> sizes;
  for (std::size_t n : {std::size_t{1000}, std::size_t{3000}, std::size_t{10000}, std::size_t{30000},
                        std::size_t{100000}, std::size_t{300000}, std::size_t{1000000},
                        std::size_t{2000000}, std::size_t{4000000}, std::size_t{10000000}})
    if (n <= c_.growth_max && (c_.quick || n >= 10000)) sizes.push_back(n);
  const std::vector<std::string> algos = {"adaptive", "cgal"};
  begin("Growth and peak memory: uniform points, " + size_name(sizes.front()) + " to " +
        size_name(sizes.back()));
  for (std::size_t n : sizes) {
    const int reps = n >= 4000000 ? 1 : c_.reps;  // one run each from 4e6: time budget
    for (int rep = 0; rep < reps; ++rep)
      for (std::size_t j = 0; j < algos.size(); ++j) {
        const std::string& algo = algos[(j + static_cast<std::size_t>(rep)) % algos.size()];
        Spec s = spec(algo, "uniform", n, rep);
        s.warm = true;
        s.verify = rep == 0 && algo != "cgal" && n <= 1000000;
        r_.run("growth", rep, s);
      }
  }
  DataFile dat(c_.out + "/growth.dat",
               "# n adaptive_ns min max cgal_ns min max adaptive_warm_ns cgal_warm_ns "
               "adaptive_peak_B cgal_peak_B adaptive_cpu_ns cgal_cpu_ns");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t n : sizes) {
    const double per = 1e9 / static_cast<double>(n);
    const auto a = select(r_, match("growth", "adaptive", "uniform", n));
    const auto g = select(r_, match("growth", "cgal", "uniform", n));
    const Summary at = summarize(a, "wall", per), gt = summarize(g, "wall", per);
    const Summary aw = summarize(a, "wall_warm", per), gw = summarize(g, "wall_warm", per);
    const Summary ac = summarize(a, "cpu", per), gc = summarize(g, "cpu", per);
    const double bytes = 1024.0 / static_cast<double>(n);
    const Summary am = summarize(a, "maxrss_kb", bytes), gm = summarize(g, "maxrss_kb", bytes);
    const Summary ah = summarize(a, "hwm_kb", bytes), gh = summarize(g, "hwm_kb", bytes);
    rows.push_back({grouped_digits(n), cell(at, 3), fmt(ac.median), fmt(aw.median), cell(gt, 3),
                    fmt(gc.median), fmt(gw.median), fixed(gt.median / at.median, 2),
                    fixed(gc.median / ac.median, 2), fixed(at.median / std::log2(double(n)), 1),
                    fixed(am.median, 0), fixed(gm.median, 0), fixed(ah.median, 0),
                    fixed(gh.median, 0)});
    dat.row() << n << ' ' << at.median << ' ' << at.min << ' ' << at.max << ' ' << gt.median << ' '
        << gt.min << ' ' << gt.max << ' ' << aw.median << ' ' << gw.median << ' ' << am.median
        << ' ' << gm.median << ' ' << ac.median << ' ' << gc.median << '\n';
  }
  md += "ns per point, median (min–max) of the wall time of the cold runs (fresh process), the "
        "median CPU time (user + system) of the same runs, and the median wall time of a warm "
        "second run in the same process; reps: " + std::to_string(c_.reps) + " (one from 4e6). "
        "Peak: whole-process ru_maxrss / n, and the peak resident set during the call alone "
        "(VmHWM after a reset, input resident: 16 B/point for both). Plots: `growth.svg`, "
        "`memory.svg`.\n\n";
  md += table({"n", "sweepcircle ns/pt", "CPU", "warm", "CGAL ns/pt", "CPU", "warm",
               "CGAL ÷ sweepcircle", "CPU: CGAL ÷ sweepcircle",
               "sweepcircle ns/pt ÷ log2 n", "sweepcircle peak B/pt", "CGAL peak B/pt",
               "sweepcircle B/pt during call", "CGAL B/pt during call"},
              rows);
  check_triangle_counts("growth");
  end();
}

}  // namespace sweepcircle::bench
