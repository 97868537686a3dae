// SPDX-License-Identifier: MIT
#include "format.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <utility>

namespace sweepcircle::bench {

std::string fmt(double v, int precision) {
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

std::string grouped_digits(std::size_t v) {
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), " ");
  return s;
}

std::string size_name(std::size_t n) {
  for (std::size_t p = 10, e = 1; p <= n; p *= 10, ++e)
    for (std::size_t m = 1; m <= 9; ++m)
      if (n == m * p) return std::to_string(m) + "e" + std::to_string(e);
  return grouped_digits(n);
}

std::string count_text(double v) {
  return std::isfinite(v) && v >= 0 ? grouped_digits(static_cast<std::size_t>(v)) : std::string("—");
}

std::string table(const std::vector<std::string>& head,
                  const std::vector<std::vector<std::string>>& rows) {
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

DataFile::DataFile(std::string path, const std::string& header) : path_(std::move(path)) {
  body_ << header << '\n';
  std::remove(path_.c_str());  // no stale data from an earlier run
}

std::ostream& DataFile::row() {
  rows_ = true;
  return body_;
}

DataFile::~DataFile() {
  if (rows_) std::ofstream(path_) << body_.str();
}

}  // namespace sweepcircle::bench
