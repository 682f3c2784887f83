// Whole text files read and written in one call (text_file.hpp).
#include "magfx/analysis/text_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace magfx::analysis {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out || !(out << text)) throw std::runtime_error(path + ": cannot write");
}

}  // namespace magfx::analysis
