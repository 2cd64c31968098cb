// corpus.hpp - the files of corpus/counterexamples (SPEC 5), for the replay tests.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace dexrot::claims {

/// Every <dir>/<entry>.json under `root` (corpus/counterexamples) whose
/// folder name starts with `prefix` ("" for all), sorted.
inline std::vector<std::filesystem::path> corpus_entries(const std::filesystem::path& root,
                                                         const std::string& prefix = "") {
  std::vector<std::filesystem::path> out;
  if (!std::filesystem::exists(root)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        e.path().parent_path().filename().string().rfind(prefix, 0) == 0)
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace dexrot::claims
