// SPDX-License-Identifier: MIT
// sweepcircle_paper: a description of the machine and the build, for the results file.
#pragma once

#include <sys/utsname.h>
#include <unistd.h>

#include <CGAL/version.h>
#include <boost/version.hpp>

#include <ctime>
#include <fstream>
#include <string>
#include <vector>

namespace sweepcircle::bench {

inline std::string first_line_with(const char* file, const std::string& prefix) {
  std::ifstream f(file);
  std::string line;
  while (std::getline(f, line))
    if (line.compare(0, prefix.size(), prefix) == 0) {
      const auto colon = line.find(':');
      std::string v = colon == std::string::npos ? line : line.substr(colon + 1);
      while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.erase(v.begin());
      return v;
    }
  return "?";
}

inline std::string file_text(const char* file) {
  std::ifstream f(file);
  std::string line;
  std::getline(f, line);
  return f || !line.empty() ? line : "?";
}

/// /proc/loadavg (1, 5 and 15 minute load averages): how busy the shared machine was.
inline std::string load_average() { return file_text("/proc/loadavg"); }

inline std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

/// Markdown bullet list: CPU, cores, memory, OS, compiler, flags, library versions, load.
inline std::string machine_description() {
  utsname u{};
  uname(&u);
  int processors = 0;
  {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
      if (line.compare(0, 9, "processor") == 0) ++processors;
  }
  std::string s;
  auto item = [&s](const std::string& k, const std::string& v) { s += "- " + k + ": " + v + "\n"; };
  item("date", utc_now());
  item("CPU", first_line_with("/proc/cpuinfo", "model name") + ", " +
                  first_line_with("/proc/cpuinfo", "cpu MHz") + " MHz, cache " +
                  first_line_with("/proc/cpuinfo", "cache size"));
  item("logical CPUs", std::to_string(processors) + " (online: " +
                           std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) +
                           "; shared with other users of the machine)");
  item("memory", first_line_with("/proc/meminfo", "MemTotal"));
  item("transparent huge pages", file_text("/sys/kernel/mm/transparent_hugepage/enabled"));
  item("OS", std::string(u.sysname) + " " + u.release + " " + u.machine);
  item("compiler", std::string(
#if defined(__clang__)
                       "clang "
#elif defined(__GNUC__)
                       "g++ "
#endif
                       ) + __VERSION__);
#ifdef SWEEPCIRCLE_BENCH_BUILD
  item("build", SWEEPCIRCLE_BENCH_BUILD);
#endif
  item("CGAL", CGAL_VERSION_STR);
  item("Boost", std::to_string(BOOST_VERSION / 100000) + "." +
                    std::to_string(BOOST_VERSION / 100 % 1000) + "." +
                    std::to_string(BOOST_VERSION % 100));
  if (const char* commit = std::getenv("SWEEPCIRCLE_BENCH_COMMIT")) item("commit", commit);
  return s;
}

}  // namespace sweepcircle::bench
