// SPDX-License-Identifier: MIT
// sweepcircle_paper: runs each measurement in a fresh child process (this program re-executed
// with --child, see measure.h), logs it to stderr and raw.tsv, and keeps every record for the
// tables. A failed or unverified run of a robust algorithm is noted as a problem.
#pragma once

#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "run_spec.h"

namespace sweepcircle::bench {

/// One run as the tables see it: the section and repetition it belongs to, what ran, what came out.
struct Record {
  std::string section;
  int rep = 0;
  Spec spec;
  Result result;
};

/// Every algorithm but the FloatKernel is expected to finish, verify and match CGAL.
bool robust(const std::string& algo);

class Runner {
 public:
  /// self: this program's executable; raw_path: raw.tsv, one line per run.
  Runner(std::string self, const std::string& raw_path);

  /// Runs spec in a child and records it. The reference lasts only until the next run (records
  /// grows): copy the result to keep it.
  const Record& run(const std::string& section, int rep, const Spec& spec);

  std::vector<Record> records;
  std::vector<std::string> problems;

 private:
  Result execute(const Spec& spec);

  std::string self_;
  std::ofstream raw_;
};

using Filter = std::function<bool(const Record&)>;

/// The records f accepts, in the order they ran.
std::vector<const Record*> select(const Runner& r, const Filter& f);

/// The runs of one algorithm on one point set family, size and tilt within a section.
Filter match(const std::string& section, const std::string& algo, const std::string& family,
             std::size_t n, double tilt = 0);

}  // namespace sweepcircle::bench
