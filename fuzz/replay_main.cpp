// SPDX-License-Identifier: MIT
// Replay driver for builds without a fuzzing engine: runs every file of the given files and
// directories (recursively) through LLVMFuzzerTestOneInput, so ctest replays the corpus. A
// target reports a failure by aborting, which fails the test.
// Usage: fuzz_TARGET PATH...   (arguments starting with '-' are ignored, as libFuzzer flags)
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// The input being run, named by the abort handler (targets report failures by aborting).
char current_input[4096];

extern "C" void name_current_input(int) {
  const char prefix[] = "replay: failing input: ";
  (void)!write(2, prefix, sizeof prefix - 1);
  (void)!write(2, current_input, std::strlen(current_input));
  (void)!write(2, "\n", 1);
}

void run_file(const std::filesystem::path& path) {
  std::snprintf(current_input, sizeof current_input, "%s", path.c_str());
  std::ifstream file(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(file)),
                                std::istreambuf_iterator<char>());
  // A copy in its own allocation, so ASan sees reads past the end of the input.
  std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
  LLVMFuzzerTestOneInput(data.empty() ? nullptr : data.data(), data.size());
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::signal(SIGABRT, name_current_input);
  std::size_t runs = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!arg.empty() && arg[0] == '-') continue;
    std::error_code error;
    if (fs::is_directory(arg, error)) {
      std::vector<fs::path> files;
      for (const auto& entry : fs::recursive_directory_iterator(arg))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());  // deterministic order
      for (const auto& f : files) run_file(f), ++runs;
    } else if (fs::is_regular_file(arg, error)) {
      run_file(arg), ++runs;
    } else {
      std::fprintf(stderr, "replay: %s: no such file or directory\n", arg.c_str());
      return 2;
    }
  }
  if (runs == 0) {
    std::fprintf(stderr, "replay: no inputs (an empty corpus replays nothing)\n");
    return 2;
  }
  std::printf("replay: %zu inputs ran without a failure\n", runs);
  return 0;
}
