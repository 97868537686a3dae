# SPDX-License-Identifier: MIT
# >>> SET BEFORE SUBMITTING: homepage, main_repo (the repository the Dockerfile's
# >>> SWEEPCIRCLE_REPOSITORY clones) and primary_contact are placeholders.
homepage: "https://github.com/REPLACE-WITH-OWNER/sweepcircle"
language: c++
primary_contact: "REPLACE-WITH-MAINTAINER@example.org"
main_repo: "https://github.com/REPLACE-WITH-OWNER/sweepcircle"
file_github_issue: true
# Only what fuzz/oss-fuzz/local.sh builds and replays (fuzz/README.md, "OSS-Fuzz"): MSan needs
# an instrumented libc++ and honggfuzz has no Debian package, so neither has been tried.
fuzzing_engines:
  - libfuzzer
  - afl
sanitizers:
  - address
  - undefined
architectures:
  - x86_64
