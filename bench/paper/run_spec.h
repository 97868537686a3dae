// SPDX-License-Identifier: MIT
// sweepcircle_paper: what one measured run is (Spec, passed to the child as key=value arguments)
// and what it reported (Result, read back from the one line child_main prints). Apart from
// measure.h so that the driver's files know the protocol without compiling CGAL.
#pragma once

#include <cstdint>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sweepcircle::bench {

/// One configuration. Passed to the child as key=value arguments.
struct Spec {
  std::string algo = "adaptive";  ///< adaptive | exact | float | counting | cgal
  std::string family = "uniform";
  std::size_t n = 1000;
  std::uint64_t seed = 1;
  double tilt = 0;                ///< grid only
  double k = 0;                   ///< Options::hash_k (0: cbrt(n))
  std::string path = "automatic"; ///< Options::algorithm: automatic | sweep | incremental
  std::string basin = "ratio";    ///< none | angle | ratio
  bool stats = false;             ///< Options::collect_stats
  bool verify = false;            ///< run sweepcircle::verify after the timed run
  bool warm = false;              ///< time a second run in the same process (memory touched)
  std::string frontier_file;      ///< where to write Stats::frontier_samples
  unsigned timeout = 900;         ///< seconds before the child is killed (SIGALRM)

  std::vector<std::string> args() const {
    std::ostringstream k_text, tilt_text;
    k_text.precision(17);
    tilt_text.precision(17);
    k_text << k;
    tilt_text << tilt;
    std::vector<std::string> a = {
        "algo=" + algo,           "family=" + family,         "n=" + std::to_string(n),
        "seed=" + std::to_string(seed), "tilt=" + tilt_text.str(), "k=" + k_text.str(),
        "basin=" + basin,         "path=" + path,             "stats=" + std::to_string(stats),
        "verify=" + std::to_string(verify), "warm=" + std::to_string(warm),
        "timeout=" + std::to_string(timeout)};
    if (!frontier_file.empty()) a.push_back("frontier=" + frontier_file);
    return a;
  }

  static Spec parse(const std::vector<std::string>& args) {
    Spec s;
    for (const std::string& a : args) {
      const auto eq = a.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("expected key=value, got '" + a + "'");
      const std::string key = a.substr(0, eq), value = a.substr(eq + 1);
      if (key == "algo") s.algo = value;
      else if (key == "family") s.family = value;
      else if (key == "n") s.n = static_cast<std::size_t>(std::stod(value));
      else if (key == "seed") s.seed = std::stoull(value);
      else if (key == "tilt") s.tilt = std::stod(value);
      else if (key == "k") s.k = std::stod(value);
      else if (key == "basin") s.basin = value;
      else if (key == "path") s.path = value;
      else if (key == "stats") s.stats = value == "1";
      else if (key == "verify") s.verify = value == "1";
      else if (key == "warm") s.warm = value == "1";
      else if (key == "timeout") s.timeout = static_cast<unsigned>(std::stoul(value));
      else if (key == "frontier") s.frontier_file = value;
      else throw std::invalid_argument("unknown key '" + key + "'");
    }
    return s;
  }
};

/// What a run reports: numbers by name, or an error.
struct Result {
  bool ok = false;
  std::string error;
  std::map<std::string, double> v;
  double get(const std::string& key, double fallback = -1) const {
    const auto it = v.find(key);
    return it == v.end() ? fallback : it->second;
  }
  bool has(const std::string& key) const { return v.count(key) != 0; }
};

/// Parses the child's result line.
inline Result parse_result(const std::string& output) {
  Result r;
  const auto at = output.rfind("result ok=");
  if (at == std::string::npos) {
    r.error = "no result line";
    return r;
  }
  std::string line = output.substr(at);
  line = line.substr(0, line.find('\n'));
  const auto err = line.find(" error=");
  if (err != std::string::npos) {
    r.error = line.substr(err + 7);
    line = line.substr(0, err);
  }
  std::istringstream in(line.substr(7));
  std::string pair;
  while (in >> pair) {
    const auto eq = pair.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = pair.substr(0, eq);
    const double value = std::stod(pair.substr(eq + 1));
    if (key == "ok") r.ok = value == 1;
    else r.v[key] = value;
  }
  if (!r.ok && r.error.empty()) r.error = "failed";
  return r;
}

}  // namespace sweepcircle::bench
