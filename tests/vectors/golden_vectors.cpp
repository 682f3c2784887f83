// The committed golden vector sets (vectors/golden/sets.txt) regenerated with their command lines
// and diffed byte for byte; the manifest is compared without its "generator" block (the git
// revision changes with every commit). Regenerate with scripts/regen-golden.sh.
#include <gtest/gtest.h>

#include <boost/json.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "magfx/vectors/replay.hpp"
#include "support/scratch.hpp"
#include "vectors_options.hpp"

namespace {

using namespace magfx::test_support;
using namespace magfx::vectors;
namespace fs = std::filesystem;

struct golden_set {
  std::string spec, scenario;
  std::vector<std::string> args;
};

std::vector<golden_set> sets() {
  std::ifstream in(std::string(MAGFX_SOURCE_DIR) + "/vectors/golden/sets.txt");
  std::vector<golden_set> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    golden_set s;
    ss >> s.spec >> s.scenario;
    s.args = {"--spec", s.spec, "--scenario", s.scenario};
    for (std::string w; ss >> w;) s.args.push_back(w);
    s.args.insert(s.args.end(), {"--out", "vectors/golden/" + s.spec + "/" + s.scenario});
    out.push_back(s);
  }
  return out;
}

boost::json::value manifest_without_generator(const fs::path& p) {
  boost::json::value v = boost::json::parse(file_bytes(p));
  v.as_object().erase("generator");
  return v;
}

TEST(GoldenVectors, sets_file_lists_every_shipped_spec) {
  const auto s = sets();
  ASSERT_GE(s.size(), 5U);
  for (const char* spec : {"default-16", "low-power-12", "precise-24"})
    EXPECT_TRUE(std::any_of(s.begin(), s.end(), [&](const golden_set& g) {
      return g.spec == spec;
    })) << spec;
}

TEST(GoldenVectors, regenerated_sets_equal_the_committed_files) {
  const fs::path src = fs::path(MAGFX_SOURCE_DIR);
  const fs::path tmp = scratch_path("golden", "regen");
  fs::create_directories(tmp);
  const fs::path cwd = fs::current_path();
  fs::current_path(tmp);  // the recorded --out is relative, as in scripts/regen-golden.sh
  for (const golden_set& g : sets()) {
    const fs::path rel = fs::path("vectors/golden") / g.spec / g.scenario;
    ASSERT_TRUE(fs::exists(src / rel / "manifest.json")) << rel << ": run scripts/regen-golden.sh";
    const generate_result r = run_vectors(*magfx::app::parse_vectors_args(g.args), nullptr);
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(src / rel)) {
      const std::string name = e.path().filename().string();
      ASSERT_TRUE(fs::exists(tmp / rel / name)) << rel / name << " is no longer generated";
      if (name == "manifest.json") {
        EXPECT_EQ(manifest_without_generator(e.path()),
                  manifest_without_generator(tmp / rel / name))
            << rel / name << " differs: scripts/regen-golden.sh regenerates it";
      } else {
        EXPECT_TRUE(file_bytes(e.path()) == file_bytes(tmp / rel / name))
            << rel / name << " differs: scripts/regen-golden.sh regenerates it";
        ++files;
      }
    }
    EXPECT_EQ(files, r.files.size())
        << rel << ": generated files and committed files differ in number";
    // The committed folder is consistent in itself.
    replay_options ro;
    ro.vectors_dir = (src / rel).string();
    const replay_report rep = replay(ro);
    EXPECT_TRUE(rep.ok()) << rel << "\n" << rep.text();
  }
  fs::current_path(cwd);
  fs::remove_all(tmp);
}

}  // namespace
