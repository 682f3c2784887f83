// Output folders of a new, empty or --force-replaced run (output_folder.hpp).
#include "magfx/ref/output_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace magfx::ref {

namespace fs = std::filesystem;

bool is_plain_file_name(std::string_view name) {
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of(std::string_view("/\\\0", 3)) == std::string_view::npos;
}

namespace {

std::string some_names(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < 3; ++i) s += (i ? ", " : "") + names[i];
  return names.size() > 3 ? s + ", ..." : s;
}

}  // namespace

std::vector<std::string> prepare_output_folder(const std::string& dir, bool force,
                                               const output_listing& listing) {
  if (dir.empty()) throw std::invalid_argument("--out: no output folder given");
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) {
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir + ": cannot create folder: " + ec.message());
    return {};
  }
  if (!fs::is_directory(st))
    throw std::invalid_argument(dir + ": --out exists and is not a folder");
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path().filename().string());
  std::sort(entries.begin(), entries.end());
  if (entries.empty()) return {};
  const std::string hint =
      "give a new or empty folder, or --force to replace an earlier run's "
      "files (only those its " +
      listing.file + " names are removed)";
  if (!force)
    throw std::invalid_argument(dir + ": the output folder is not empty (" +
                                std::to_string(entries.size()) +
                                " entries: " + some_names(entries) + "); " + hint);
  const fs::path list_path = fs::path(dir) / listing.file;
  const fs::file_status ls = fs::symlink_status(list_path, ec);
  if (!fs::is_regular_file(ls))
    throw std::invalid_argument(dir + ": --force: no " + listing.file +
                                " of an earlier run (or not a plain file), so nothing in the "
                                "folder is known to be ours; " +
                                hint);
  std::set<std::string> listed{listing.file};
  for (const std::string& n : listing.names(list_path.string())) {
    if (!is_plain_file_name(n))
      throw std::invalid_argument(list_path.string() + ": lists '" + n +
                                  "', not a plain file name in the folder; nothing removed");
    listed.insert(n);
  }
  std::vector<std::string> doomed, kept;
  for (const std::string& e : entries) (listed.count(e) ? doomed : kept).push_back(e);
  if (!kept.empty() && !listing.keep_unlisted)
    throw std::invalid_argument(dir + ": --force: " + some_names(kept) + " not listed in " +
                                listing.file + "; remove " + (kept.size() == 1 ? "it" : "them") +
                                " yourself (nothing removed)");
  for (const std::string& e : doomed) {
    const fs::path p = fs::path(dir) / e;
    if (fs::is_directory(fs::symlink_status(p, ec)))
      throw std::invalid_argument(p.string() +
                                  ": --force: a folder, not a file of the earlier "
                                  "run (nothing removed)");
  }
  for (const std::string& e : doomed) {
    fs::remove(fs::path(dir) / e, ec);  // a symbolic link itself, not what it names
    if (ec)
      throw std::runtime_error((fs::path(dir) / e).string() + ": cannot remove: " + ec.message());
  }
  return kept;
}

}  // namespace magfx::ref
