// Scratch paths for tests that write files, and reading a file back whole.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace magfx::test_support {

/// temp/magfx_<suite>_<name>, with nothing there (an earlier run's leftovers removed); unique per
/// suite and name, as ctest runs the tests of different files in parallel.
inline std::filesystem::path scratch_path(const std::string& suite, const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("magfx_" + suite + "_" + name);
  std::filesystem::remove_all(p);
  return p;
}

/// The file's bytes ("" when it cannot be opened).
inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace magfx::test_support
