// SPDX-License-Identifier: MIT
// The cdt-poly fixtures (../shared/fixtures/cdt-poly, artem-ogre/CDT's test inputs) as
// GoogleTest parameters: one list of files and one case name per file, shared by every suite
// that runs over them. SWEEPCIRCLE_FIXTURES_DIR comes from the test's CMake definitions.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace sweepcircle_test {

/// Every .poly file of the cdt-poly folder, sorted (empty when the folder is missing: each suite
/// asserts the count, so a missing folder fails rather than skips).
inline std::vector<std::filesystem::path> cdt_poly_files() {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(SWEEPCIRCLE_FIXTURES_DIR) / "cdt-poly", ec))
    if (entry.is_regular_file() && entry.path().extension() == ".poly") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// The case name of a fixture: its file stem with every non-alphanumeric character as '_'.
inline std::string cdt_poly_case_name(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string s = info.param.stem().string();
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

}  // namespace sweepcircle_test
