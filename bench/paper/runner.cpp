// SPDX-License-Identifier: MIT
#include "runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <utility>

#include "format.h"

namespace sweepcircle::bench {

bool robust(const std::string& algo) { return algo != "float"; }

Runner::Runner(std::string self, const std::string& raw_path)
    : self_(std::move(self)), raw_(raw_path) {
  if (!raw_) throw std::runtime_error("cannot write " + raw_path);
}

const Record& Runner::run(const std::string& section, int rep, const Spec& spec) {
  Record r{section, rep, spec, execute(spec)};
  const Result& res = r.result;
  std::fprintf(stderr, "[%s] %-8s %-9s n=%-9zu tilt=%-4g k=%-7g %s rep %d: %s\n", section.c_str(),
               spec.algo.c_str(), spec.family.c_str(), spec.n, spec.tilt, spec.k,
               spec.basin.c_str(), rep,
               res.ok ? (fmt(res.get("wall"), 4) + " s" +
                         (res.get("valid", 1) == 0 ? " INVALID" : ""))
                            .c_str()
                      : ("FAILED: " + res.error).c_str());
  if (robust(spec.algo) && (!res.ok || res.get("valid", 1) == 0))
    problems.push_back(section + ": " + spec.algo + " " + spec.family + " n=" +
                       std::to_string(spec.n) + " tilt=" + fmt(spec.tilt) + ": " +
                       (res.ok ? "verify failed" : res.error));
  raw_ << section << '\t' << rep;
  for (const std::string& a : spec.args()) raw_ << '\t' << a;
  raw_ << "\tok=" << res.ok;
  for (const auto& [k, v] : res.v) raw_ << '\t' << k << '=' << fmt(v, 17);
  if (!res.error.empty()) raw_ << "\terror=" << res.error;
  raw_ << '\n' << std::flush;
  records.push_back(std::move(r));
  return records.back();
}

Result Runner::execute(const Spec& spec) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::vector<std::string> args = {self_, "--child"};
  for (const std::string& a : spec.args()) args.push_back(a);
  std::cout.flush();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    dup2(fd[1], STDOUT_FILENO);
    close(fd[0]);
    close(fd[1]);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(self_.c_str(), argv.data());
    std::perror("execv");
    _exit(127);
  }
  close(fd[1]);
  std::string output;
  char buf[4096];
  for (ssize_t got; (got = read(fd[0], buf, sizeof buf)) != 0;) {
    if (got < 0) {
      if (errno == EINTR) continue;
      break;
    }
    output.append(buf, static_cast<std::size_t>(got));
  }
  close(fd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  Result r = parse_result(output);
  if (WIFSIGNALED(status)) {
    r.ok = false;
    const int sig = WTERMSIG(status);
    r.error = sig == SIGALRM ? "timed out after " + std::to_string(spec.timeout) + " s"
                             : std::string("killed by signal ") + strsignal(sig);
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    r.ok = false;
    r.error = "exit status " + std::to_string(WEXITSTATUS(status));
  }
  return r;
}

std::vector<const Record*> select(const Runner& r, const Filter& f) {
  std::vector<const Record*> out;
  for (const Record& rec : r.records)
    if (f(rec)) out.push_back(&rec);
  return out;
}

Filter match(const std::string& section, const std::string& algo, const std::string& family,
             std::size_t n, double tilt) {
  return [=](const Record& r) {
    return r.section == section && r.spec.algo == algo && r.spec.family == family &&
           r.spec.n == n && r.spec.tilt == tilt;
  };
}

}  // namespace sweepcircle::bench
