#pragma once
// The corpus models (corpus/*.off) by name, for the tests that run over the whole corpus.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace funsheet::testing {

inline const std::filesystem::path kCorpus = std::filesystem::path(FUNSHEET_SOURCE_DIR) / "corpus";

inline std::vector<std::string> corpus_models() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(kCorpus))
    if (e.path().extension() == ".off") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace funsheet::testing
