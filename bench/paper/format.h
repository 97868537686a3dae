// SPDX-License-Identifier: MIT
// sweepcircle_paper: how numbers, markdown tables and gnuplot data files are written. Every table
// cell goes through these, so a value missing from a run reads "—" everywhere.
#pragma once

#include <cstddef>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace sweepcircle::bench {

/// `precision` significant digits, but a whole number from 10^precision on (1107, not 1.11e+03).
std::string fmt(double v, int precision = 3);
/// `decimals` digits after the point.
std::string fixed(double v, int decimals);
/// 1 000 000: the digits in groups of three.
std::string grouped_digits(std::size_t v);
/// 1e5, 5e5, ...: a digit times a power of ten written short, any other n as grouped_digits(n).
std::string size_name(std::size_t n);
/// A count of things as grouped_digits, or "—" when the run did not report it (NaN or the
/// negative fallback of Result::get).
std::string count_text(double v);

/// A markdown table: the first column left-aligned, the others (numbers) right-aligned.
std::string table(const std::vector<std::string>& head,
                  const std::vector<std::vector<std::string>>& rows);

/// A gnuplot data file, written when it gets a row (an absent file: the plot is skipped).
class DataFile {
 public:
  DataFile(std::string path, const std::string& header);
  DataFile(const DataFile&) = delete;
  DataFile& operator=(const DataFile&) = delete;
  std::ostream& row();
  ~DataFile();

 private:
  std::string path_;
  std::ostringstream body_;
  bool rows_ = false;
};

}  // namespace sweepcircle::bench
