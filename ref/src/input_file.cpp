// Opening an input file with a message that says why it cannot be read (input_file.hpp).
#include "magfx/ref/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace magfx::ref {

std::ifstream open_input_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  const fs::file_status target = fs::status(path, ec);
  const auto refuse = [&path](const std::string& why) {
    return std::runtime_error(path + ": cannot open: " + why);
  };
  if (fs::is_symlink(link) && !fs::exists(target)) throw refuse("a dangling symbolic link");
  if (!fs::exists(target)) throw refuse("no such file");
  if (fs::is_directory(target)) throw refuse("a directory, not a file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw refuse(errno != 0 ? std::strerror(errno) : "unreadable");
  return in;
}

}  // namespace magfx::ref
