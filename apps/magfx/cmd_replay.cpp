// magfx replay: check a vector folder (hashes, widths, models) and an RTL simulation's results;
// the report as text, JUnit XML (--junit) and JSON (--json), for CI (docs/ci.md).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "magfx/analysis/text_file.hpp"
#include "magfx/vectors/replay.hpp"
#include "magfx/vectors/rtl_timing.hpp"
#include "options.hpp"
#include "progress.hpp"

namespace magfx::app {

int cmd_replay(int argc, char** argv) {
  std::string dir, results, junit, json;
  vectors::replay_options o;
  command_options opts(
      "magfx replay: check a vector folder against its manifest's SHA-256s and the models\n"
      "(fixed/ and the rtl-model architectures), and optionally an RTL simulation's results in\n"
      "the same $readmemh format (a file named <column>.hex, or a folder of them). Files are\n"
      "read in chunks: memory does not grow with the record count.\n"
      "Exit status 0 when everything matches, 1 otherwise (the first mismatching record, stage\n"
      "and bits are printed). Options");
  opts.add()("vectors", po::value(&dir)->required(), "vector folder (holds manifest.json)")(
      "results", po::value(&results), "results file or folder to compare with the expected words")(
      "no-models", "skip recomputing the outputs (hashes, widths and results only)")(
      "junit", po::value(&junit),
      "also write a JUnit XML report here (one testcase per check and column)")(
      "progress", "show progress on stderr (percentage, records/s) even when it is not a terminal");
  opts.json(&json, "also write the report as JSON here");
  opts.threads(&o.threads, default_threads(3));
  if (!opts.parse(argc, argv)) return 0;
  o.vectors_dir = dir;
  o.results = results;
  o.models = !opts.has("no-models");
  if (o.models) o.extra_models = vectors::rtl_replay_models();
  const auto line = progress_for("replay", "records", opts.has("progress"));
  if (line) o.progress = [line](std::uint64_t done, std::uint64_t total) { (*line)(done, total); };
  const vectors::replay_report r = vectors::replay(o);
  std::fputs(r.text().c_str(), stdout);
  if (!junit.empty()) analysis::write_text_file(junit, vectors::replay_junit(r));
  if (!json.empty()) analysis::write_text_file(json, vectors::replay_json(r));
  return r.ok() ? 0 : 1;
}

}  // namespace magfx::app
