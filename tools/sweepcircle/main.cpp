// SPDX-License-Identifier: MIT
// sweepcircle: the command-line program. Every failure ends here as one line on stderr,
// "sweepcircle: FILE:LINE: problem" for files, and a non-zero exit status.
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include <sweepcircle/io/input.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/triangulation.h>

#include "cli.h"

namespace {

const char* const program_help =
    "sweepcircle " SWEEPCIRCLE_VERSION_STRING
    " -- exact Delaunay triangulation by the sweep-circle algorithm\n"
    "\n"
    "Usage: sweepcircle COMMAND [ARGS...]\n"
    "\n"
    "Commands:\n"
    "  triangulate INPUT [-o OUTPUT] [--format ele|off|obj|vtk|svg] [--kernel K] [--stats] [--verify]\n"
    "                     triangulate the points of INPUT (.node, text x y, or .bin float64 pairs),\n"
    "                     or the domain of a .poly (constrained, as Triangle -p; a quality mesh\n"
    "                     with --min-angle DEG, --max-area A, --region-areas)\n"
    "  generate --dist NAME -n N [--tilt DEG] [--seed S] -o FILE\n"
    "                     write one of the paper's point distributions (or a degenerate family),\n"
    "                     or a domain as .poly (square_holes, plate, nested, random_map)\n"
    "  verify POINTS TRIANGLES\n"
    "                     check exactly that TRIANGLES (.ele) is the Delaunay triangulation of POINTS\n"
    "  triangle [-pq[ANGLE]a[AREA]S[N]AceznYQV] INPUT\n"
    "                     Triangle's command line: INPUT.node or INPUT.poly to INPUT.1.node, .1.ele,\n"
    "                     .1.poly, .1.edge, .1.neigh, quality meshes (-q, -a) by Delaunay refinement\n"
    "  help [COMMAND]     this text, or a command's\n"
    "\n"
    "Options: --help (also after a command), --version.\n"
    "Exit status: 0 success, 1 bad input or I/O error, 2 bad command line, 3 invalid triangulation.\n";

int usage_error(const std::string& command, const std::string& what) {
  const std::string help = command.empty() ? "sweepcircle --help" : "sweepcircle " + command + " --help";
  std::fprintf(stderr, "sweepcircle: %s (see '%s')\n", what.c_str(), help.c_str());
  return sweepcircle::cli::exit_usage;
}

bool wants_help(const sweepcircle::cli::Args& args) {
  for (const std::string& a : args) {
    if (a == "--") return false;
    if (a == "--help" || a == "-h") return true;
  }
  return false;
}

const char* help_of(const std::string& command) {
  using namespace sweepcircle::cli;
  if (command == "triangulate") return triangulate_help;
  if (command == "generate") return generate_help;
  if (command == "verify") return verify_help;
  if (command == "triangle") return triangle_help;
  return nullptr;
}

int dispatch(int argc, char** argv) {
  using namespace sweepcircle::cli;
  if (argc < 2) {
    std::fputs(program_help, stderr);
    return exit_usage;
  }
  const std::string command = argv[1];
  const Args args(argv + 2, argv + argc);
  if (command == "--help" || command == "-h") {
    std::fputs(program_help, stdout);
    return exit_ok;
  }
  if (command == "--version") {
    std::puts("sweepcircle " SWEEPCIRCLE_VERSION_STRING);
    return exit_ok;
  }
  if (command == "help") {
    if (args.empty()) {
      std::fputs(program_help, stdout);
      return exit_ok;
    }
    const char* help = help_of(args[0]);
    if (!help) return usage_error("", "unknown command '" + args[0] + "'");
    std::fputs(help, stdout);
    return exit_ok;
  }
  const char* help = help_of(command);
  if (!help) {
    if (!command.empty() && command[0] == '-') return usage_error("", "unknown option '" + command + "'");
    return usage_error("", "unknown command '" + command + "'");
  }
  if (wants_help(args)) {
    std::fputs(help, stdout);
    return exit_ok;
  }
  if (command == "triangulate") return run_triangulate(args);
  if (command == "generate") return run_generate(args);
  if (command == "triangle") return run_triangle(args);
  return run_verify(args);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sweepcircle::cli;
  sweepcircle::io::remove_temporaries_on_signals();  // Ctrl-C leaves no half-written temporary
  try {
    return dispatch(argc, argv);
  } catch (const UsageError& e) {
    return usage_error(e.command(), e.what());
  } catch (const sweepcircle::io::FileError& e) {
    std::fprintf(stderr, "sweepcircle: %s\n", e.what());
  } catch (const sweepcircle::InvalidInputError& e) {
    // Its text names the point when there is one (a .poly's segment and point errors are
    // reported, numbered as in the file, by poly_command.cpp).
    std::fprintf(stderr, "sweepcircle: %s\n", e.what());
  } catch (const std::bad_alloc&) {
    std::fputs("sweepcircle: out of memory\n", stderr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweepcircle: %s\n", e.what());
  }
  return exit_error;
}
