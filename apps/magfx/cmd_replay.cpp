// magfx replay: check a vector folder (hashes, widths, models) and an RTL simulation's results.
#include <cstdio>
#include <string>

#include "magfx/vectors/replay.hpp"
#include "magfx/vectors/rtl_timing.hpp"
#include "options.hpp"

namespace magfx::app {

int cmd_replay(int argc, char** argv) {
  std::string dir, results;
  command_options opts(
      "magfx replay: check a vector folder against its manifest's SHA-256s and the models\n"
      "(fixed/ and the rtl-model architectures), and optionally an RTL simulation's results in\n"
      "the same $readmemh format (a file named <column>.hex, or a folder of them).\n"
      "Exit status 0 when everything matches, 1 otherwise (the first mismatching record, stage\n"
      "and bits are printed). Options");
  opts.add()("vectors", po::value(&dir)->required(), "vector folder (holds manifest.json)")(
      "results", po::value(&results), "results file or folder to compare with the expected words")(
      "no-models", "skip recomputing the outputs (hashes, widths and results only)");
  if (!opts.parse(argc, argv)) return 0;
  vectors::replay_options o;
  o.vectors_dir = dir;
  o.results = results;
  o.models = !opts.has("no-models");
  if (o.models) o.extra_models = vectors::rtl_replay_models();
  const vectors::replay_report r = vectors::replay(o);
  std::fputs(r.text().c_str(), stdout);
  return r.ok() ? 0 : 1;
}

}  // namespace magfx::app
