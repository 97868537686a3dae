// SPDX-License-Identifier: MIT
// sweepcircle_paper: reproduces Section 4 of Biniaz & Dastghaibyfard (2011) on this machine, side
// by side with CGAL's Delaunay_triangulation_2<Epick>, and writes markdown tables and gnuplot data.
//
//   sweepcircle_paper [--quick] [--out DIR] [--sections LIST] [--sizes LIST] [--reps N]
//                     [--growth-max N] [--exact-max N] [--exact-reps N] [--stats-n N] [--grid-n N]
//                     [--k-sizes LIST] [--frontier-n N] [--boundary-max N] [--table4-sizes LIST]
//                     [--timeout SECONDS]
//   sweepcircle_paper --child key=value ...      (one measured run; used internally)
//
// Every measured run is a fresh child process (this program re-executed with --child), so the
// whole-process peak memory of each configuration is its own. Within a repetition the algorithms
// run on the same point set, one after the other, in an order rotated from one repetition to the
// next; repetitions use different seeds (the paper: "several different data sets").
//
// Exit status: 0 when every run of a robust algorithm (sweepcircle with the adaptive, exact or
// counting kernel, and CGAL) finished, passed verify (when built with it) and agreed with CGAL on
// the triangle count; 1 otherwise (the tables are written anyway); 2 for bad arguments.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "machine.h"
#include "measure.h"

namespace sweepcircle::bench {
namespace {

// ---------------------------------------------------------------------------------------------
// Configuration

const std::vector<std::string> all_sections = {"table1", "table2", "table3", "table4", "counts",
                                               "ksweep", "frontier", "growth"};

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

// ---------------------------------------------------------------------------------------------
// Running children

struct Record {
  std::string section;
  int rep = 0;
  Spec spec;
  Result result;
};

bool robust(const std::string& algo) { return algo != "float"; }

std::string fmt(double v, int precision = 3) {
  if (!std::isfinite(v)) return "—";
  char buf[64];
  if (std::fabs(v) >= std::pow(10.0, precision) && std::fabs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", v);  // 1107, not 1.11e+03
  else
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string with_commas(std::size_t v) {
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), " ");
  return s;
}

std::string size_name(std::size_t n) {
  for (std::size_t p = 10, e = 1; p <= n; p *= 10, ++e)
    for (std::size_t m = 1; m <= 9; ++m)
      if (n == m * p) return std::to_string(m) + "e" + std::to_string(e);
  return with_commas(n);
}

class Runner {
 public:
  Runner(std::string self, const std::string& raw_path) : self_(std::move(self)), raw_(raw_path) {
    if (!raw_) throw std::runtime_error("cannot write " + raw_path);
  }

  const Record& run(const std::string& section, int rep, const Spec& spec) {
    Record r{section, rep, spec, execute(spec)};
    const Result& res = r.result;
    std::fprintf(stderr, "[%s] %-8s %-9s n=%-9zu tilt=%-4g k=%-7g %s rep %d: %s\n", section.c_str(),
                 spec.algo.c_str(), spec.family.c_str(), spec.n, spec.tilt, spec.k,
                 spec.basin.c_str(), rep,
                 res.ok ? (fmt(res.get("wall"), 4) + " s" +
                           (res.get("valid", 1) == 0 ? " INVALID" : ""))
                              .c_str()
                        : ("FAILED: " + res.error).c_str());
    if (robust(spec.algo) && (!res.ok || res.get("valid", 1) == 0))
      problems.push_back(section + ": " + spec.algo + " " + spec.family + " n=" +
                         std::to_string(spec.n) + " tilt=" + fmt(spec.tilt) + ": " +
                         (res.ok ? "verify failed" : res.error));
    raw_ << section << '\t' << rep;
    for (const std::string& a : spec.args()) raw_ << '\t' << a;
    raw_ << "\tok=" << res.ok;
    for (const auto& [k, v] : res.v) raw_ << '\t' << k << '=' << fmt(v, 17);
    if (!res.error.empty()) raw_ << "\terror=" << res.error;
    raw_ << '\n' << std::flush;
    records.push_back(std::move(r));
    return records.back();
  }

  std::vector<Record> records;
  std::vector<std::string> problems;

 private:
  Result execute(const Spec& spec) {
    int fd[2];
    if (pipe(fd) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    std::vector<std::string> args = {self_, "--child"};
    for (const std::string& a : spec.args()) args.push_back(a);
    std::cout.flush();
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      dup2(fd[1], STDOUT_FILENO);
      close(fd[0]);
      close(fd[1]);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(self_.c_str(), argv.data());
      std::perror("execv");
      _exit(127);
    }
    close(fd[1]);
    std::string output;
    char buf[4096];
    for (ssize_t got; (got = read(fd[0], buf, sizeof buf)) != 0;) {
      if (got < 0) {
        if (errno == EINTR) continue;
        break;
      }
      output.append(buf, static_cast<std::size_t>(got));
    }
    close(fd[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    Result r = parse_result(output);
    if (WIFSIGNALED(status)) {
      r.ok = false;
      const int sig = WTERMSIG(status);
      r.error = sig == SIGALRM ? "timed out after " + std::to_string(spec.timeout) + " s"
                               : std::string("killed by signal ") + strsignal(sig);
    } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      r.ok = false;
      r.error = "exit status " + std::to_string(WEXITSTATUS(status));
    }
    return r;
  }

  std::string self_;
  std::ofstream raw_;
};

// ---------------------------------------------------------------------------------------------
// Summaries

struct Summary {
  int runs = 0, failed = 0, invalid = 0;
  double median = NAN, min = NAN, max = NAN;
};

double median_of(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

using Filter = std::function<bool(const Record&)>;

std::vector<const Record*> select(const Runner& r, const Filter& f) {
  std::vector<const Record*> out;
  for (const Record& rec : r.records)
    if (f(rec)) out.push_back(&rec);
  return out;
}

Summary summarize(const std::vector<const Record*>& recs, const std::string& key = "wall",
                  double scale = 1) {
  Summary s;
  std::vector<double> v;
  for (const Record* r : recs) {
    ++s.runs;
    if (!r->result.ok) {
      ++s.failed;
      continue;
    }
    if (r->result.get("valid", 1) == 0) ++s.invalid;
    if (r->result.has(key)) v.push_back(r->result.get(key) * scale);
  }
  if (!v.empty()) {
    s.median = median_of(v);
    s.min = *std::min_element(v.begin(), v.end());
    s.max = *std::max_element(v.begin(), v.end());
  }
  return s;
}

std::string cell(const Summary& s, int precision = 3) {
  if (s.runs == 0) return "—";
  if (s.failed == s.runs) return "failed";
  std::string c = fmt(s.median, precision);
  if (s.runs - s.failed > 1) c += " (" + fmt(s.min, precision) + "–" + fmt(s.max, precision) + ")";
  if (s.failed) c += " [" + std::to_string(s.failed) + " failed]";
  if (s.invalid) c += " ✗invalid";
  return c;
}

std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows) {
  std::string t = "|";
  for (const std::string& h : head) t += " " + h + " |";
  t += "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) t += i == 0 ? "---|" : "--:|";
  t += "\n";
  for (const auto& row : rows) {
    t += "|";
    for (const std::string& c : row) t += " " + c + " |";
    t += "\n";
  }
  return t;
}

std::string algo_label(const std::string& a) {
  if (a == "adaptive") return "sweepcircle AdaptiveKernel";
  if (a == "exact") return "sweepcircle ExactKernel<>";
  if (a == "float") return "sweepcircle FloatKernel";
  if (a == "counting") return "sweepcircle Counting<Adaptive>";
  if (a == "cgal") return "CGAL DT2<Epick>";
  return a;
}

Filter match(const std::string& section, const std::string& algo, const std::string& family,
             std::size_t n, double tilt = 0) {
  return [=](const Record& r) {
    return r.section == section && r.spec.algo == algo && r.spec.family == family &&
           r.spec.n == n && r.spec.tilt == tilt;
  };
}

std::string load_average() { return file_text("/proc/loadavg"); }

/// One-parameter least squares f ~ a * i^(2/3) (the paper's leading term, Figure 13), and the
/// relative root-mean-square error of the fit.
std::pair<double, double> fit_two_thirds(const std::vector<std::pair<double, double>>& samples) {
  double sxy = 0, sxx = 0;
  for (const auto& [i, f] : samples) {
    const double x = std::cbrt(i * i);
    sxy += x * f;
    sxx += x * x;
  }
  const double a = sxx > 0 ? sxy / sxx : NAN;
  double se = 0, sf = 0;
  for (const auto& [i, f] : samples) {
    const double e = f - a * std::cbrt(i * i);
    se += e * e;
    sf += f * f;
  }
  return {a, sf > 0 ? std::sqrt(se / sf) : NAN};
}

/// A gnuplot data file, written when it gets a row (an absent file: the plot is skipped).
class DataFile {
 public:
  DataFile(std::string path, const std::string& header) : path_(std::move(path)) {
    body_ << header << '\n';
    std::remove(path_.c_str());  // no stale data from an earlier run
  }
  std::ostream& row() {
    rows_ = true;
    return body_;
  }
  ~DataFile() {
    if (rows_) std::ofstream(path_) << body_.str();
  }

 private:
  std::string path_;
  std::ostringstream body_;
  bool rows_ = false;
};

// ---------------------------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------------------------
// The sections

class Paper {
 public:
  Paper(const Config& c, Runner& r) : c_(c), r_(r) {}

  std::string md;  // the results file, section by section

  void table1() {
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
          with_commas(c_.boundary_max) + ". ExactKernel<>: " +
          std::to_string(c_.exact_reps) + " run(s), up to n = " + with_commas(c_.exact_max) + ". Peak: whole-process ru_maxrss / n (includes the input "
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
          rows.push_back({family == "boundary" ? "boundary (T4)" : family, with_commas(n),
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

  /// Table 4 on its own: the boundary sets at the paper's sizes and beyond, beside CGAL and the
  /// paper's own CPU times (its machine, its CGAL), with the path the guarantee took.
  void table4() {
    const std::vector<std::string> algos = {"adaptive", "float", "cgal"};
    begin("Table 4: boundary point sets at the paper's sizes and on to " + with_commas(c_.table4_sizes.back()));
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
               : r.get("st_switched") > 0   ? "incremental after " + with_commas(static_cast<std::size_t>(r.get("st_switched")))
                                            : "incremental";
      }
      std::string paper_cgal = "—", paper_sc = "—", paper_ratio = "—";
      for (const auto& row : paper)
        if (static_cast<std::size_t>(row[0]) == n)
          paper_cgal = fmt(row[1]), paper_sc = fmt(row[2]), paper_ratio = fixed(row[1] / row[2], 1);
      const double per = 1e9 / static_cast<double>(n);
      rows.push_back({with_commas(n), cell(a), fixed(a.median * per, 0), cell(f), cell(g), fixed(g.median * per, 0),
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

  void table2() {
    const std::vector<double> tilts = {0, 10, 20, 30, 40, 45, 50, 60, 70, 80, 89.5};
    const std::vector<std::string> algos = {"adaptive", "float", "cgal"};
    const std::size_t side = static_cast<std::size_t>(std::ceil(std::sqrt(double(c_.grid_n))));
    const int reps = std::max(1, std::min(c_.reps, 2));
    begin("Table 2: " + with_commas(c_.grid_n) + " points on " + std::to_string(side) + "×" +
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
        legal = with_commas(static_cast<std::size_t>(st[0]->result.get("st_legalized")));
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

  void table3() {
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
      rows.push_back({family, with_commas(n), fmt(init), fmt(tri), fmt(fin), fmt(call),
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

  void counts() {
    struct Case {
      std::string label, family;
      double tilt;
    };
    const std::vector<Case> cases = {{"uniform", "uniform", 0},   {"gaussian", "gaussian", 0},
                                     {"clusters", "clusters", 0}, {"grid-60", "grid", 60},
                                     {"boundary", "boundary", 0}};
    const std::vector<std::string> basins = {"none", "angle", "ratio"};
    const std::size_t n = c_.stats_n;
    begin("Tables 5–8: counts per site at n = " + with_commas(n));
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
    auto count = [](double v) {
      return std::isfinite(v) ? with_commas(static_cast<std::size_t>(v)) : std::string("—");
    };
    auto paper = [](const PaperCounts* p, double PaperCounts::*field, int decimals) {
      return p ? (decimals < 0 ? with_commas(static_cast<std::size_t>(p->*field))
                               : fixed(p->*field, decimals))
               : std::string("—");
    };

    md += "One run per row (seed 1), default k = ∛n; boundary at n = " +
          with_commas(std::min(n, c_.boundary_max)) + ". The paper's figures are for its own 1M "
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
      rows.push_back({c.label, count(get(st[c.label]["ratio"], "triangles")),
                      count(get(st[c.label]["none"], "st_flips")), count(flips_angle),
                      count(flips_ratio), fixed(100 * (1 - flips_ratio / flips_angle), 1) + " %",
                      count(get(st[c.label]["ratio"], "st_legalized")),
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
      rows.push_back({c.label, count(get(r, "st_hash")), fixed(t, 2), fixed(l, 2), fixed(t + l, 2),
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
      rows.push_back({c.label, count(get(r, "st_basins")), fixed(per_site(r, "st_walk"), 3),
                      fixed(per_site(r, "st_basin_triangles"), 3),
                      count(get(r, "st_final_triangles")),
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

  void ksweep() {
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
        // Two runs, the faster kept: on a shared machine the minimum is the least disturbed.
        Result res = r_.run("ksweep", 0, s).result;  // copy: records may reallocate
        const Result again = r_.run("ksweep", 1, s).result;
        if (!res.ok || !again.ok) continue;
        if (again.get("st_sec_tri") < res.get("st_sec_tri")) res = again;
        const double sites = res.get("st_sites");
        const double t = res.get("st_table") / sites, l = res.get("st_list") / sites;
        const double tri = res.get("st_sec_tri");
        const std::string mark = k == std::cbrt(double(n)) ? " (∛n)" : k == std::sqrt(double(n)) ? " (√n)" : "";
        rows.push_back({with_commas(n), fmt(k, 4) + mark, count(res.get("st_hash")), fmt(tri),
                        fixed(res.get("wall") / double(n) * 1e9, 0), fixed(t, 2), fixed(l, 2),
                        fixed(t + l, 2)});
        dat.row() << k << ' ' << res.get("st_hash") << ' ' << tri << ' ' << res.get("wall") / double(n) * 1e9
            << ' ' << t << ' ' << l << ' ' << t + l << '\n';
      }
    }
    md += "Faster of two runs per k (seed 1), statistics on. \"triangulation s\" is the sweep phase "
          "(the paper's Figure 11); ns/point is the whole call. Plots: `ksweep_time.svg`, "
          "`ksweep_searches.svg`.\n\n";
    md += table({"n", "k", "h", "triangulation s", "ns/point", "table-search/site",
                 "list-search/site", "total/site"},
                rows);
    end();
  }

  void frontier() {
    struct Case {
      std::string label, family;
      double tilt;
    };
    const std::vector<Case> cases = {{"uniform", "uniform", 0},
                                     {"gaussian", "gaussian", 0},
                                     {"clusters", "clusters", 0},
                                     {"grid-60", "grid", 60}};
    const std::size_t n = c_.frontier_n;
    begin("Figure 13: frontier size against swept points, n = " + with_commas(n));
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
          if (x >= i) return with_commas(static_cast<std::size_t>(f));
        return std::string("—");
      };
      rows.push_back({c.label, with_commas(samples.size()),
                      samples.empty() ? "—" : with_commas(static_cast<std::size_t>(samples.back().second)),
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

  void growth() {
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
      rows.push_back({with_commas(n), cell(at, 3), fmt(ac.median), fmt(aw.median), cell(gt, 3),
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

 private:
  Spec spec(const std::string& algo, const std::string& family, std::size_t n, int rep) const {
    Spec s;
    s.algo = algo;
    s.family = family;
    s.n = n;
    s.seed = static_cast<std::uint64_t>(rep) + 1;
    s.timeout = c_.timeout;
    return s;
  }

  void begin(const std::string& title) {
    md += "\n## " + title + "\n\n";
    load_ = load_average();
    std::fprintf(stderr, "== %s\n", title.c_str());
  }
  void end() {
    md += "\nLoad average (1, 5, 15 min) before: " + load_ + "; after: " + load_average() + ".\n";
  }

  /// Every algorithm must produce as many triangles as CGAL on the same point set (2n - b - 2,
  /// whatever the triangulation): a cheap cross-check of each run against another program.
  void check_triangle_counts(const std::string& section) {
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

  static std::string count(double v) {
    return std::isfinite(v) && v >= 0 ? with_commas(static_cast<std::size_t>(v)) : std::string("—");
  }

  const Config& c_;
  Runner& r_;
  std::string load_;
};

int driver(int argc, char** argv) {
  Config c;
  try {
    c = parse_config(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweepcircle_paper: %s\n", e.what());
    return 2;
  }
  if (std::system(("mkdir -p '" + c.out + "'").c_str()) != 0) {
    std::fprintf(stderr, "sweepcircle_paper: cannot create %s\n", c.out.c_str());
    return 2;
  }
  char self[4096];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) {
    std::fprintf(stderr, "sweepcircle_paper: cannot find its own executable\n");
    return 2;
  }
  self[len] = 0;

  std::string command = "sweepcircle_paper";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  std::string md = "# sweepcircle: the paper's Section 4 on this machine\n\n";
  md += "Generated by `" + command + "` (through `bench/run.sh`). Discussion beside the paper's "
        "figures: `bench/results/README.md`.\n\n";
  md += machine_description();
  md += "- load average at start: " + load_average() + "\n";

  Runner runner(self, c.out + "/raw.tsv");
  Paper paper(c, runner);
  const std::string path = c.out + "/paper.md";
  // Written after every section too, so an interrupted run keeps what it measured.
  auto partial = [&] { std::ofstream(path) << md << paper.md << "\n(run in progress)\n"; };
  using Section = void (Paper::*)();
  const std::pair<const char*, Section> sections[] = {
      {"table1", &Paper::table1}, {"table2", &Paper::table2},     {"table3", &Paper::table3},
      {"table4", &Paper::table4},
      {"counts", &Paper::counts}, {"ksweep", &Paper::ksweep},     {"frontier", &Paper::frontier},
      {"growth", &Paper::growth}};
  try {
    for (const auto& [name, run] : sections)
      if (c.sections.count(name)) {
        (paper.*run)();
        partial();
      }
  } catch (const std::exception& e) {
    runner.problems.push_back(std::string("driver: ") + e.what());
  }
  md += paper.md;
  md += "\n## Problems\n\n";
  if (runner.problems.empty()) md += "None: every run of a robust algorithm finished, verified "
                                     "(where verify was run) and matched CGAL's triangle count.\n";
  for (const std::string& p : runner.problems) md += "- " + p + "\n";
  md += "\nFinished " + utc_now() + ", load average " + load_average() + ".\n";

  std::ofstream f(path);
  f << md;
  std::cout << md;
  if (!f) {
    std::fprintf(stderr, "sweepcircle_paper: cannot write %s\n", path.c_str());
    return 1;
  }
  std::fprintf(stderr, "sweepcircle_paper: wrote %s (%zu runs, %zu problems)\n", path.c_str(),
               runner.records.size(), runner.problems.size());
  return runner.problems.empty() ? 0 : 1;
}

}  // namespace
}  // namespace sweepcircle::bench

int main(int argc, char** argv) {
  using namespace sweepcircle::bench;
  if (argc >= 2 && std::string(argv[1]) == "--child") {
    try {
      return child_main(Spec::parse(std::vector<std::string>(argv + 2, argv + argc)));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sweepcircle_paper --child: %s\n", e.what());
      return 2;
    }
  }
  return driver(argc, argv);
}
