# Placeholders: replace homepage, main_repo and primary_contact with the real ones when submitting.
homepage: "https://github.com/sweepcircle/sweepcircle"
language: c++
primary_contact: "sweepcircle-maintainers@example.org"
main_repo: "https://github.com/sweepcircle/sweepcircle"
file_github_issue: true
fuzzing_engines:
  - libfuzzer
  - afl
  - honggfuzz
sanitizers:
  - address
  - undefined
  - memory
architectures:
  - x86_64
