# OSS-Fuzz project file (projects/dexrot/project.yaml in google/oss-fuzz, or
# .clusterfuzzlite/project.yaml for ClusterFuzzLite). See fuzz/README.md.
homepage: "https://example.invalid/dexrot"   # the project's home page
language: c++
primary_contact: "maintainers@example.invalid"  # a maintainer's address
main_repo: "https://example.invalid/dexrot.git"
# Ubuntu 24.04 images: CMake >= 3.22 and Boost >= 1.74 (20.04 has 3.16 / 1.71).
base_os_version: ubuntu-24-04
fuzzing_engines:
  - libfuzzer   # the one tried (build.sh with $LIB_FUZZING_ENGINE=-fsanitize=fuzzer)
sanitizers:
  - address
  - undefined
# Not memory: GMP and MPFR come from the distribution, uninstrumented.
