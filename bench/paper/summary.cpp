// SPDX-License-Identifier: MIT
#include "summary.h"

#include <algorithm>

#include "format.h"

namespace sweepcircle::bench {
namespace {

double median_of(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

Summary summarize(const std::vector<const Record*>& recs, const std::string& key,
                  double scale) {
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

std::string cell(const Summary& s, int precision) {
  if (s.runs == 0) return "—";
  if (s.failed == s.runs) return "failed";
  std::string c = fmt(s.median, precision);
  if (s.runs - s.failed > 1) c += " (" + fmt(s.min, precision) + "–" + fmt(s.max, precision) + ")";
  if (s.failed) c += " [" + std::to_string(s.failed) + " failed]";
  if (s.invalid) c += " ✗invalid";
  return c;
}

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

}  // namespace sweepcircle::bench
