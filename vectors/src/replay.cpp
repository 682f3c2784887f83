// magfx replay: the folder checks (replay_folder.hpp), then the streamed comparisons
// (replay_stream.hpp), into one report.
#include "magfx/vectors/replay.hpp"

#include "replay_folder.hpp"
#include "replay_stream.hpp"

namespace magfx::vectors {

std::string replay_report::text() const {
  std::string s;
  for (const auto& c : checked) s += "ok: " + c + "\n";
  for (const auto& p : problems) s += "FAIL: " + p + "\n";
  s += problems.empty() ? "replay: all checks passed\n"
                        : "replay: " + std::to_string(problems.size()) + " problem(s)\n";
  return s;
}

replay_report replay(const replay_options& o) {
  replay_report rep;
  detail::replay_folder f;
  f.dir = std::filesystem::path(o.vectors_dir);
  f.m = read_manifest((f.dir / "manifest.json").string());
  rep.vectors_dir = o.vectors_dir;
  rep.records = f.m.count;
  detail::check_entries(f, rep);
  detail::check_hashes(f, rep);
  detail::check_columns(f, rep);
  detail::check_column_set(f, rep);
  detail::compare_streamed(f, o, rep);
  return rep;
}

}  // namespace magfx::vectors
