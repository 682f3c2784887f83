// Opening an input file with a message that says why it cannot be read.
#pragma once

#include <fstream>
#include <string>

namespace magfx::ref {

/// Opens `path` for reading (binary, so the bytes are the file's). Throws std::runtime_error
/// "path: cannot open: <why>" with why "no such file", "a dangling symbolic link", "a directory,
/// not a file" or the system's reason (e.g. "Permission denied").
std::ifstream open_input_file(const std::string& path);

}  // namespace magfx::ref
