// Whole text files read and written in one call (text_file.hpp).
#include "magfx/analysis/text_file.hpp"

#include "magfx/ref/json_reader.hpp"
#include "magfx/ref/output_file.hpp"

namespace magfx::analysis {

// ref's reader, so that analysis and ref read files (and word their errors) alike.
std::string read_text_file(const std::string& path) {
  return ref::read_text_file(path);
}

void write_text_file(const std::string& path, const std::string& text) {
  ref::write_file(path, text);
}

}  // namespace magfx::analysis
