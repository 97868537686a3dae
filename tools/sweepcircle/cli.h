// SPDX-License-Identifier: MIT
// The sweepcircle program's commands and the conventions they share.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace sweepcircle {
namespace cli {

/// Exit statuses (also in the --help text).
enum Exit : int {
  exit_ok = 0,
  exit_error = 1,    ///< bad input file, cannot write, out of memory
  exit_usage = 2,    ///< unknown command or option, bad option value
  exit_invalid = 3,  ///< the verifier found the triangulation invalid
};

/// A mistake on the command line; main() prints it with a pointer to --help.
class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& command, const std::string& what)
      : std::runtime_error(what), command_(command) {}
  const std::string& command() const noexcept { return command_; }

 private:
  std::string command_;
};

using Args = std::vector<std::string>;

int run_triangulate(const Args& args);
int run_triangulate_poly(const Args& args);  ///< a .poly input (poly_command.cpp)
int run_generate(const Args& args);
int run_verify(const Args& args);
int run_triangle(const Args& args);  ///< Triangle's command line (triangle_command.cpp)

extern const char* const triangulate_help;
extern const char* const generate_help;
extern const char* const verify_help;
extern const char* const triangle_help;

}  // namespace cli
}  // namespace sweepcircle
