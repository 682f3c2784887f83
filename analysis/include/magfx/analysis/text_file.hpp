// Whole text files read and written in one call, with errors that name the file.
#pragma once

#include <string>

namespace magfx::analysis {

/// The bytes of `path`; throws std::runtime_error("PATH: cannot open").
std::string read_text_file(const std::string& path);

/// Replaces `path` with `text` (magfx::ref::write_file: atomically, every write error checked);
/// throws std::runtime_error("PATH: write failed: REASON").
void write_text_file(const std::string& path, const std::string& text);

}  // namespace magfx::analysis
