// replay_main.cpp - the second shape of every harness: without libFuzzer,
// main() replays inputs through the same LLVMFuzzerTestOneInput.
//
//   fuzz_<harness> DIR_OR_FILE...   replays every regular file (directories:
//                                   their files, sorted by name) and fails when
//                                   there is none (a missing seed corpus).
// A finding aborts inside the harness (harness.hpp), so the ctest test fails
// with the harness's message. This file is not linked into libFuzzer builds.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

int main(int argc, char** argv) {
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int a = 1; a < argc; ++a) {
    fs::path p(argv[a]);
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    } else if (fs::is_regular_file(p)) {
      inputs.push_back(p);
    } else {
      std::cerr << argv[0] << ": no such file or directory: " << p << "\n";
      return 2;
    }
  }
  if (inputs.empty()) {
    std::cerr << argv[0] << ": no inputs to replay (usage: " << argv[0]
              << " CORPUS_DIR_OR_FILE...; the seed corpus lives in corpus/fuzz/<harness>/)\n";
    return 2;
  }
  auto start = std::chrono::steady_clock::now();
  std::size_t bytes = 0;
  for (const auto& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    std::vector<char> buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes += buf.size();
    // A copy of exactly the input's size, so reads past the end are caught by sanitizers.
    std::vector<std::uint8_t> data(buf.begin(), buf.end());
    LLVMFuzzerTestOneInput(data.empty() ? nullptr : data.data(), data.size());
  }
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ fuzz replay ] " << fs::path(argv[0]).filename().string() << ": " << inputs.size() << " inputs ("
            << bytes << " bytes) replayed in " << static_cast<long long>(ms) << " ms, no finding\n";
  return 0;
}
