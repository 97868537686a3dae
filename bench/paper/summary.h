// SPDX-License-Identifier: MIT
// sweepcircle_paper: the numbers a table shows for a set of runs (median and range of one
// reported value, failures counted), and the fit of the frontier's growth.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "runner.h"

namespace sweepcircle::bench {

struct Summary {
  int runs = 0, failed = 0, invalid = 0;
  double median = NAN, min = NAN, max = NAN;
};

/// key (times scale) over the runs that finished; NaN figures when none reported it.
Summary summarize(const std::vector<const Record*>& recs, const std::string& key = "wall",
                  double scale = 1);

/// "median (min–max)", with the failed and invalid runs marked.
std::string cell(const Summary& s, int precision = 3);

/// One-parameter least squares f ~ a * i^(2/3) (the paper's leading term, Figure 13), and the
/// relative root-mean-square error of the fit.
std::pair<double, double> fit_two_thirds(const std::vector<std::pair<double, double>>& samples);

}  // namespace sweepcircle::bench
