// The run-time search for the shipped specs/ and data/ (share_dir.hpp).
#include "magfx/ref/share_dir.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace magfx::ref {

namespace fs = std::filesystem;

namespace {

std::mutex& hints_mutex() {
  static std::mutex m;
  return m;
}
std::vector<fs::path>& hints() {
  static std::vector<fs::path> h;
  return h;
}

bool holds_specs(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "specs", ec);
}

/// The files of the binaries that may hold this code: the object dladdr names (a shared
/// library, or the executable) and /proc/self/exe.
std::vector<fs::path> own_binaries() {
  std::vector<fs::path> bins;
  std::error_code ec;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&holds_specs), &info) != 0 && info.dli_fname != nullptr &&
      fs::path(info.dli_fname).is_absolute())
    bins.push_back(fs::weakly_canonical(info.dli_fname, ec));
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) bins.push_back(exe);
  return bins;
}

}  // namespace

bool add_share_dir_hint(const fs::path& dir) {
  const std::lock_guard lock(hints_mutex());
  hints().push_back(dir);
  return true;
}

fs::path share_dir() {
  if (const char* env = std::getenv("MAGFX_SHARE_DIR"); env != nullptr && *env != '\0') {
    if (holds_specs(env)) return env;
    throw std::runtime_error(std::string("MAGFX_SHARE_DIR=") + env +
                             ": no specs/ folder there (it names <prefix>/share/magfx)");
  }
  std::string looked;
  for (const fs::path& bin : own_binaries())
    for (fs::path d = bin.parent_path(); !d.empty(); d = d.parent_path()) {
      if (holds_specs(d / "share" / "magfx")) return d / "share" / "magfx";
      if (d == d.parent_path()) break;
    }
  for (const fs::path& bin : own_binaries())
    looked += (looked.empty() ? "" : ", ") + bin.parent_path().string() + " and above";
  const std::lock_guard lock(hints_mutex());
  for (const fs::path& h : hints()) {
    if (holds_specs(h)) return h;
    looked += ", " + h.string();
  }
  throw std::runtime_error("magfx: cannot find the shipped specs/ and data/ (share/magfx near " +
                           looked + "); set MAGFX_SHARE_DIR to <prefix>/share/magfx");
}

fs::path shipped_path(const std::string& relative) {
  return share_dir() / relative;
}

}  // namespace magfx::ref
